#pragma once
// Memory for a volume's voxels as a reader fills them. A fresh allocation of
// tens of megabytes is mapped page by page on first touch, and on this
// project's machines (virtual, 4 KiB pages) those page faults cost more than
// reading the file: a 256^3 int16 volume took 280 ms to load against 2 ms to
// read its bytes (bench_reader_load). Asking for transparent huge pages
// (madvise, where the kernel offers them) makes it 17 faults instead of 8192.
#include <cstddef>
#include <vector>

namespace voxflow::io {

// `bytes` zeroed bytes, backed by huge pages where the system allows.
std::vector<std::byte> voxelBuffer(std::size_t bytes);

// For a buffer that grows (a .nii.gz step): the same, for its new size.
void resizeVoxelBuffer(std::vector<std::byte>& buffer, std::size_t bytes);

}  // namespace voxflow::io
