#include "voxflow/io/input_file.h"

#include "voxflow/io/regular_file.h"

namespace voxflow::io {

// The same open-and-fstat as every other input (regular_file.h), so that a
// FIFO, a device or a folder is named the same way wherever it is given.
std::uint64_t requireRegularFile(const std::filesystem::path& path) { return InputFile(path, "volume file").size(); }

bool isFolder(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec);
}

}  // namespace voxflow::io
