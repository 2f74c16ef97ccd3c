#include "voxflow/data/brick_ranges.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace voxflow {
namespace {

template <typename T>
void computeRanges(const Volume& volume, glm::ivec3 bricks, std::vector<glm::vec2>& out) {
  const glm::ivec3 d = volume.dimensions();
  const std::byte* data = volume.bytes().data();
  const std::size_t rowBytes = static_cast<std::size_t>(d.x) * sizeof(T);
  std::vector<T> row(static_cast<std::size_t>(d.x));
  // Per brick column along x: the running min/max of the current (y, z) row
  // folded into every brick whose apron-extended box contains the row, then
  // each row's x-range per brick. Rows are visited once per brick row that
  // contains them (at most two in y, two in z), so the whole pass reads
  // each voxel at most four times, sequentially.
  std::vector<float> lo(out.size(), std::numeric_limits<float>::max());
  std::vector<float> hi(out.size(), std::numeric_limits<float>::lowest());
  constexpr int B = BrickRanges::kSize;
  for (int z = 0; z < d.z; ++z) {
    // Brick layers whose voxel range [bz*B - 1, bz*B + B] holds z.
    const int bz0 = std::max(0, (z - B) / B), bz1 = std::min(bricks.z - 1, (z + 1) / B);
    for (int y = 0; y < d.y; ++y) {
      const int by0 = std::max(0, (y - B) / B), by1 = std::min(bricks.y - 1, (y + 1) / B);
      std::memcpy(row.data(), data + (static_cast<std::size_t>(z) * d.y + y) * rowBytes, rowBytes);
      for (int bx = 0; bx < bricks.x; ++bx) {
        const int x0 = std::max(0, bx * B - 1), x1 = std::min(d.x - 1, bx * B + B);
        float rl = std::numeric_limits<float>::max(), rh = std::numeric_limits<float>::lowest();
        for (int x = x0; x <= x1; ++x) {
          const float v = static_cast<float>(row[static_cast<std::size_t>(x)]);
          if constexpr (std::is_floating_point_v<T>)
            if (!std::isfinite(v)) continue;
          rl = std::min(rl, v);
          rh = std::max(rh, v);
        }
        for (int bz = bz0; bz <= bz1; ++bz) {
          if (z < bz * B - 1 || z > bz * B + B) continue;
          for (int by = by0; by <= by1; ++by) {
            if (y < by * B - 1 || y > by * B + B) continue;
            const std::size_t i = static_cast<std::size_t>((bz * bricks.y + by) * bricks.x + bx);
            lo[i] = std::min(lo[i], rl);
            hi[i] = std::max(hi[i], rh);
          }
        }
      }
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = lo[i] <= hi[i] ? glm::vec2(lo[i], hi[i]) : glm::vec2(0.0f);
}

}  // namespace

BrickRanges::BrickRanges(const Volume& volume)
    : bricks_((volume.dimensions() + glm::ivec3(kSize - 1)) / kSize),
      ranges_(static_cast<std::size_t>(bricks_.x) * bricks_.y * bricks_.z) {
  switch (volume.voxelType()) {
    case VoxelType::UInt8: computeRanges<std::uint8_t>(volume, bricks_, ranges_); break;
    case VoxelType::Int16: computeRanges<std::int16_t>(volume, bricks_, ranges_); break;
    case VoxelType::UInt16: computeRanges<std::uint16_t>(volume, bricks_, ranges_); break;
    case VoxelType::Float32: computeRanges<float>(volume, bricks_, ranges_); break;
    case VoxelType::UInt32: computeRanges<std::uint32_t>(volume, bricks_, ranges_); break;
  }
}

}  // namespace voxflow
