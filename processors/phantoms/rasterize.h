#pragma once
// Turning signed distances into voxels with a partial-volume edge, for the
// phantom generators. Only the voxels in a shape's bounding box are visited,
// which is what keeps a 256^3 phantom under a second on one core.
//
// Grid convention (as in Volume): an n^3 grid over model space [0,1]^3, voxel
// (i,j,k) centred at ((i+0.5)/n, (j+0.5)/n, (k+0.5)/n), x fastest.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "phantoms/shapes.h"

namespace voxflow::phantom_raster {

// Fraction of a voxel covered by a shape whose surface is `sdf` model units
// away: a linear ramp over one voxel (0.5 on the surface), which gives the
// smooth edges that gradient shading and edge detection want.
inline float coverage(float sdf, float voxelsPerUnit) {
  return std::clamp(0.5f - sdf * voxelsPerUnit, 0.0f, 1.0f);
}

// Rounds a value to the nearest byte, clamped to 0..255 (inline: std::lround
// is a libm call, measurable at 16 million voxels a step).
inline std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f) + 0.5f);
}

// Paints `intensity` over what is there, weighted by coverage (a later layer
// hides an earlier one where it is solid, blends at its edge).
inline void paintOver(std::uint8_t& voxel, float intensity, float cover) {
  if (cover <= 0.0f) return;
  voxel = toByte(voxel + (intensity - voxel) * cover);
}

// Keeps the brighter of what is there and `intensity * cover` (union of
// shapes of one tissue: overlapping tubes do not darken each other).
inline void paintMax(std::uint8_t& voxel, float intensity, float cover) {
  const std::uint8_t v = toByte(intensity * cover);
  if (v > voxel) voxel = v;
}

// A zeroed n^3 uint8 grid, in the storage type Volume takes.
inline std::vector<std::byte> blankGrid(int n) {
  return std::vector<std::byte>(static_cast<std::size_t>(n) * n * n, std::byte{0});
}
inline std::uint8_t* cells(std::vector<std::byte>& grid) {
  return reinterpret_cast<std::uint8_t*>(grid.data());
}

// Calls f(voxel, modelPoint) for every voxel whose centre lies within one
// voxel of `box` (the edge ramp reaches half a voxel beyond the surface).
// `voxels` is the n^3 grid (uint8 aliases the Volume's std::byte storage,
// which the language allows for unsigned char).
template <typename F>
void forEachVoxelNear(std::uint8_t* voxels, int n, const ModelBox& box, F&& f) {
  const auto first = [&](float lo) { return std::max(0, static_cast<int>(std::floor(lo * n - 1.5f))); };
  const auto last = [&](float hi) { return std::min(n - 1, static_cast<int>(std::ceil(hi * n + 0.5f))); };
  const glm::ivec3 a(first(box.lo.x), first(box.lo.y), first(box.lo.z));
  const glm::ivec3 b(last(box.hi.x), last(box.hi.y), last(box.hi.z));
  const float inv = 1.0f / static_cast<float>(n);
  for (int k = a.z; k <= b.z; ++k) {
    const float z = (k + 0.5f) * inv;
    for (int j = a.y; j <= b.y; ++j) {
      const float y = (j + 0.5f) * inv;
      std::uint8_t* row = voxels + (static_cast<std::size_t>(k) * n + j) * n;
      for (int i = a.x; i <= b.x; ++i) f(row[i], glm::vec3((i + 0.5f) * inv, y, z));
    }
  }
}

}  // namespace voxflow::phantom_raster
