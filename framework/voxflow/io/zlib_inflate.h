#pragma once
// Inflating a zlib or gzip stream (a MetaImage .zraw, a .mha's compressed
// data; through GzipReader, the one zlib wrapper) into exactly the number of
// bytes its header claims: decompression stops there, however much more the
// stream would give, and the output
// grows only as data arrives, so a lying header allocates nothing it does
// not get.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace voxflow::io {

// Inflates the stream starting at byte `offset` of `path`. Throws
// std::runtime_error naming the file when the stream is corrupt or ends
// before `bytes` were produced.
std::vector<std::byte> inflateExactly(const std::filesystem::path& path, std::uint64_t offset, std::uint64_t bytes);

}  // namespace voxflow::io
