#pragma once
// Wide stored integers (int32, uint32, int64, a NIfTI label map's float32)
// made into the integer types a Volume holds, exactly or not at all: the
// values are scanned first, and only when every one is a whole number that
// fits uint16 (or, with negatives, int16), else uint32, are they narrowed,
// in place. A label map's values are names, so rounding them or making them
// float would silently change which label a voxel has; the readers refuse
// instead.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "voxflow/data/voxel_type.h"

namespace voxflow {

struct StoredValueRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool whole = true;  // every value a finite whole number
};

// Widens `range` by the values of type T in `bytes` (machine order).
template <typename T>
void scanStoredValues(const std::vector<std::byte>& bytes, StoredValueRange& range) {
  const std::size_t n = bytes.size() / sizeof(T);
  for (std::size_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, bytes.data() + i * sizeof(T), sizeof(T));
    const double d = static_cast<double>(v);
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(d) || d != std::floor(d)) range.whole = false;
    }
    range.lo = std::min(range.lo, d);
    range.hi = std::max(range.hi, d);
  }
}

// The narrowest type that holds every value of `range` exactly: uint16 for
// 0..65535, int16 for -32768..32767 with negatives, uint32 for
// 0..4294967295; nullopt when none does.
inline std::optional<VoxelType> narrowTypeFor(const StoredValueRange& range) {
  if (!range.whole) return std::nullopt;
  if (range.lo > range.hi) return VoxelType::UInt16;  // no values
  if (range.lo >= 0.0 && range.hi <= 65535.0) return VoxelType::UInt16;
  if (range.lo >= -32768.0 && range.hi <= 32767.0) return VoxelType::Int16;
  if (range.lo >= 0.0 && range.hi <= 4294967295.0) return VoxelType::UInt32;
  return std::nullopt;
}

// Rewrites the T values of `bytes` (T of 4 or 8 bytes) as `to` (UInt16,
// Int16 or UInt32) in place and shrinks the buffer: element i moves to byte
// 2*i or 4*i, never ahead of element i's own bytes, so a forward pass is
// safe. The values must fit (checked by narrowTypeFor before).
template <typename T>
void narrowInPlace(std::vector<std::byte>& bytes, VoxelType to) {
  static_assert(sizeof(T) >= 4);
  const std::size_t n = bytes.size() / sizeof(T);
  if (to == VoxelType::UInt32) {
    for (std::size_t i = 0; i < n; ++i) {
      T v;
      std::memcpy(&v, bytes.data() + i * sizeof(T), sizeof(T));
      const auto d = static_cast<std::uint32_t>(v);
      std::memcpy(bytes.data() + 4 * i, &d, 4);
    }
    bytes.resize(4 * n);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, bytes.data() + i * sizeof(T), sizeof(T));
    if (to == VoxelType::UInt16) {
      const auto d = static_cast<std::uint16_t>(v);
      std::memcpy(bytes.data() + 2 * i, &d, 2);
    } else {
      const auto d = static_cast<std::int16_t>(v);
      std::memcpy(bytes.data() + 2 * i, &d, 2);
    }
  }
  bytes.resize(2 * n);
}

}  // namespace voxflow
