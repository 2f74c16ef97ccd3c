#pragma once
// Byte-order conversion of voxel buffers. Files store voxels in their
// writer's byte order; a Volume holds them in the machine's.
#include <bit>
#include <cstddef>
#include <span>

namespace voxflow::io {

// Reverses the bytes of each `elementSize`-byte element of `bytes` in place
// (elementSize 1 leaves them as they are).
void swapBytesInPlace(std::span<std::byte> bytes, std::size_t elementSize);

// True when data written in big-endian order must be swapped on this machine.
constexpr bool needsSwap(bool dataIsBigEndian) {
  return dataIsBigEndian != (std::endian::native == std::endian::big);
}

}  // namespace voxflow::io
