#pragma once
// What a processor may use while it runs. Owned by the application (CLI,
// editor, test), never global. GL members are null where no GL context
// exists; a processor that needs one reports that as its error.
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace voxflow {

class InputPolicy;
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
  // Which files processors may read (input_policy.h): readers call
  // checkInputPath(ctx, path). Null: any file the user can read.
  const InputPolicy* inputs = nullptr;
  // When set, the evaluation hands control back by about this time (the
  // editor's frame budget): a processor whose work can be split (a
  // RayCaster renders bands of rows, a VolumeSource reads on a thread) does
  // what fits, says so with Processor::continueLater(), and goes on in the
  // next evaluation; processors downstream of it wait. Unset (CLI, tests,
  // exports, Python): everything runs to the end in one evaluation.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  bool pastDeadline() const { return deadline && std::chrono::steady_clock::now() >= *deadline; }

  // The error every GL processor reports without a context (and, with
  // `textures`, without the volume texture cache): "<processor> needs an
  // OpenGL context ...", saying how to get one. Throws std::runtime_error.
  void requireGl(std::string_view processor, bool textures = true) const {
    if (gl != nullptr && (!textures || volumeTextures != nullptr)) return;
    throw std::runtime_error(std::string(processor) +
                             " needs an OpenGL context (none was given: run with a GL context, e.g. `voxflow "
                             "render`, which makes a headless EGL one)");
  }
};

}  // namespace voxflow
