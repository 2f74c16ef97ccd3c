#pragma once
// Writing a file so that a failure never leaves half of it: the content goes
// to a temporary file in the same directory, is flushed to the disk (fsync),
// and is renamed over the target only when complete; then the folder is
// flushed too, so the rename survives a power cut. The previous file
// survives any failure. Saving through a symbolic link replaces the link's
// target and keeps the link; the replaced file's mode (and owner and group,
// as far as permitted) carry over to the new one.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace voxflow {

// Calls `write` with a stream on a temporary file, then renames it to `path`.
// Throws std::runtime_error naming the path when writing or renaming fails
// (and removes the temporary file).
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace voxflow
