#pragma once
// What a processor may use while it runs. Owned by the application (CLI,
// editor, test), never global. GL members are null where no GL context
// exists; a processor that needs one reports that as its error.
#include <filesystem>
#include <functional>
#include <string_view>

namespace voxflow {

class OutputPolicy;

namespace gl {
class Context;
class VolumeTextures;
}  // namespace gl

struct EvaluationContext {
  gl::Context* gl = nullptr;
  gl::VolumeTextures* volumeTextures = nullptr;
  // Progress of long work (file loading): fraction in [0,1] and what is done.
  std::function<void(float, std::string_view)> progress;
  // Where files may be written (output_policy.h): processors that write call
  // checkedOutputPath(ctx, path). Null: no file may be written.
  const OutputPolicy* outputs = nullptr;
};

}  // namespace voxflow
