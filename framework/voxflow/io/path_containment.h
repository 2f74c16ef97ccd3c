#pragma once
// Whether a file lies inside a folder, the one rule behind every file
// policy (which files a header may name, where a workspace may write, what
// it may read): both are made absolute, '.' and '..' removed and symbolic
// links resolved as far as the path exists, so "out/../../.bashrc" or a
// link inside the folder that points elsewhere is outside.
#include <filesystem>

namespace voxflow::io {

// Absolute, normal, symbolic links resolved as far as the path exists.
std::filesystem::path resolvedPath(const std::filesystem::path& p);
// Both already resolved (resolvedPath); the folder itself is not inside.
bool isInsideFolder(const std::filesystem::path& file, const std::filesystem::path& folder);

}  // namespace voxflow::io
