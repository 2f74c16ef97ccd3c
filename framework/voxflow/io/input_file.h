#pragma once
// Volume inputs must be regular files (or, where a reader scans one, a
// folder): a FIFO would block the reader forever and /dev/zero never ends.
#include <cstdint>
#include <filesystem>

namespace voxflow::io {

// Throws std::runtime_error naming the file: "file not found", "is a FIFO
// (named pipe), not a regular file", "is a character device, ...".
// Returns the file's size.
std::uint64_t requireRegularFile(const std::filesystem::path& path);

// Whether `path` is a folder (following links); false for anything missing.
bool isFolder(const std::filesystem::path& path);

}  // namespace voxflow::io
