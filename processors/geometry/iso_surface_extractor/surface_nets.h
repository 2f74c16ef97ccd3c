#pragma once
// Extracting a triangle mesh from a scalar grid (no GL): naive surface nets.
//
// Each cell (the cube between 2x2x2 voxel centres) whose corners lie on both
// sides of the level gets one vertex, the mean of the points where its
// edges cross the level (linear interpolation along each edge); each grid
// edge that crosses the level joins the four cells around it with a quad
// (two triangles). The surface is closed wherever it stays inside the grid
// and has about half the triangles of marching cubes, with better shaped
// ones; a vertex lies within its cell, on the level surface up to the
// curvature inside one cell (a sphere of radius r voxels: about 3 / (8 r)
// voxel inwards). Triangles are wound counter-clockwise seen from outside
// (the side of the values below the level), so their normals point there.
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/mesh.h"

namespace voxflow {

struct ScalarGrid {
  glm::ivec3 dims{0};
  std::vector<float> values;  // x fastest
  float at(int x, int y, int z) const {
    return values[(static_cast<std::size_t>(z) * dims.y + y) * dims.x + x];
  }
};

// The level set {value == level} of `grid`, "inside" being value >= level.
// Positions are in voxel index coordinates (voxel centre i at i), transformed
// by `indexToWorld`; normals are the area-weighted face normals. `cancelled`
// is asked once per slice and ends the work early (an empty part) when true.
MeshPart extractSurfaceNets(const ScalarGrid& grid, float level, const glm::mat4& indexToWorld,
                            const std::function<bool()>& cancelled = {});

}  // namespace voxflow
