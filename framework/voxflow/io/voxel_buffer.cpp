#include "voxflow/io/voxel_buffer.h"

#include <sys/mman.h>

#include <cstdint>

namespace voxflow::io {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

// Advises huge pages for the whole 2 MiB pages inside [data, data + bytes).
// Only advice: a kernel without THP ignores it, and the buffer works either way.
void adviseHugePages(std::byte* data, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  if (bytes < 2 * kHugePage) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHugePage - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace

void resizeVoxelBuffer(std::vector<std::byte>& buffer, std::size_t bytes) {
  if (bytes > buffer.capacity()) {
    // Reserve (untouched memory), advise, then touch: the advice must come
    // before the first write to a page.
    std::vector<std::byte> bigger;
    bigger.reserve(bytes);
    adviseHugePages(bigger.data(), bytes);
    bigger.assign(buffer.begin(), buffer.end());
    buffer.swap(bigger);
  }
  buffer.resize(bytes);
}

std::vector<std::byte> voxelBuffer(std::size_t bytes) {
  std::vector<std::byte> buffer;
  resizeVoxelBuffer(buffer, bytes);
  return buffer;
}

}  // namespace voxflow::io
