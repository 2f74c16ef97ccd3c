#include "voxflow/io/byte_order.h"

#include <algorithm>
#include <stdexcept>

namespace voxflow::io {

void swapBytesInPlace(std::span<std::byte> bytes, std::size_t elementSize) {
  if (elementSize <= 1) return;
  if (bytes.size() % elementSize != 0) {
    throw std::invalid_argument("swapBytesInPlace: buffer is not a whole number of elements");
  }
  for (std::size_t i = 0; i < bytes.size(); i += elementSize) {
    std::reverse(bytes.begin() + i, bytes.begin() + i + elementSize);
  }
}

}  // namespace voxflow::io
