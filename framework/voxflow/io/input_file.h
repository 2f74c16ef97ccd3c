#pragma once
// Volume inputs must be regular files (or, where a reader scans one, a
// folder): a FIFO would block the reader forever and /dev/zero never ends.
#include <cstdint>
#include <filesystem>

namespace voxflow::io {

// Throws FileReadError (regular_file.h, a std::runtime_error) naming the
// file: "x.nii: cannot open the volume file: not a regular file (a FIFO)".
// Returns the file's size. Only for files that a library opens itself
// (nifticlib, DCMTK); what Voxflow reads itself is opened with InputFile.
std::uint64_t requireRegularFile(const std::filesystem::path& path);

// Whether `path` is a folder (following links); false for anything missing.
bool isFolder(const std::filesystem::path& path);

}  // namespace voxflow::io
