#pragma once
// A box of voxels of a grid: [lo, hi) per axis. The bricks of sort-last
// rendering (sortlast/kd_partition.h) and the part of a volume a reader
// reads (io/part_read.h) are such boxes.
#include <glm/glm.hpp>

namespace voxflow {

struct VoxelBox {
  glm::ivec3 lo{0};
  glm::ivec3 hi{0};
  glm::ivec3 size() const { return hi - lo; }
  long long voxels() const { return static_cast<long long>(size().x) * size().y * size().z; }
  bool operator==(const VoxelBox&) const = default;
  // Not empty and inside a grid of `dims` voxels.
  bool isInside(glm::ivec3 dims) const {
    return glm::all(glm::greaterThanEqual(lo, glm::ivec3(0))) && glm::all(glm::lessThanEqual(hi, dims)) &&
           glm::all(glm::lessThan(lo, hi));
  }
};

}  // namespace voxflow
