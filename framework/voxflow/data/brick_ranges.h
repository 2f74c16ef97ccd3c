#pragma once
// The value range of every brick of a volume: what empty-space skipping
// needs to know which bricks a transfer function makes invisible (DVR), which
// hold no isosurface (ISO) and which cannot raise a ray's maximum (MIP).
//
// A brick is kSize^3 voxels; brick b covers the voxel coordinates
// u in [b * kSize, (b + 1) * kSize) (voxel i's centre at u = i + 0.5, so the
// model point p lies at u = p * dims). Its range includes a one-voxel apron
// on every side: a trilinear sample at any point of the brick blends voxels
// floor(u - 0.5) and floor(u - 0.5) + 1, which lie within the apron, so every
// sample the ray takes inside a brick lies within the brick's range.
//
// Computed once per volume (VolumeTextures keeps it next to the volume's
// texture); values are the stored ones (not normalised), as floats.
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/volume.h"

namespace voxflow {

class BrickRanges {
 public:
  static constexpr int kSize = 8;

  explicit BrickRanges(const Volume& volume);

  // Bricks per axis: ceil(dims / kSize).
  glm::ivec3 bricks() const { return bricks_; }
  std::size_t count() const { return ranges_.size(); }
  // Index of brick (x, y, z), x fastest.
  std::size_t index(glm::ivec3 b) const {
    return static_cast<std::size_t>((b.z * bricks_.y + b.y) * bricks_.x + b.x);
  }
  // (min, max) of brick i, in stored values (non-finite floats ignored; a
  // brick of only non-finite values reads (0, 0)).
  glm::vec2 range(std::size_t i) const { return ranges_[i]; }
  const std::vector<glm::vec2>& ranges() const { return ranges_; }

 private:
  glm::ivec3 bricks_;
  std::vector<glm::vec2> ranges_;
};

}  // namespace voxflow
