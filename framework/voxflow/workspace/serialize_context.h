#pragma once
// What a property needs to turn itself into JSON and back: the folder of the
// workspace file, so file paths are stored relative to it.
#include <filesystem>

namespace voxflow {

struct SerializeContext {
  std::filesystem::path baseDir;  // empty: paths are kept as they are
};

}  // namespace voxflow
