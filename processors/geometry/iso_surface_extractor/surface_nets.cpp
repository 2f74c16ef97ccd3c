#include "geometry/iso_surface_extractor/surface_nets.h"

#include <array>
#include <limits>

namespace voxflow {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// The cube's corners (bit 0: +x, bit 1: +y, bit 2: +z) and its 12 edges.
constexpr std::array<std::array<int, 2>, 12> kEdges{{{0, 1}, {2, 3}, {4, 5}, {6, 7},    // along x
                                                     {0, 2}, {1, 3}, {4, 6}, {5, 7},    // along y
                                                     {0, 4}, {1, 5}, {2, 6}, {3, 7}}};  // along z

glm::vec3 cornerOffset(int c) { return {float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1)}; }

}  // namespace

MeshPart extractSurfaceNets(const ScalarGrid& grid, float level, const glm::mat4& indexToWorld,
                            const std::function<bool()>& cancelled) {
  MeshPart part;
  const glm::ivec3 n = grid.dims;
  if (n.x < 2 || n.y < 2 || n.z < 2) return part;
  const glm::ivec3 cells = n - 1;
  // The vertex of each cell of two neighbouring z slices of cells (the quads
  // of slice z join cells of z-1 and z only).
  const std::size_t sliceCells = static_cast<std::size_t>(cells.x) * cells.y;
  std::vector<std::uint32_t> vertexOf(2 * sliceCells, kNone);
  auto cellIndex = [&](int x, int y, int z) -> std::uint32_t& {
    return vertexOf[(z & 1) * sliceCells + static_cast<std::size_t>(y) * cells.x + x];
  };
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, bool flip) {
    if (a == kNone || b == kNone || c == kNone || d == kNone) return;
    if (flip) std::swap(b, d);
    part.indices.insert(part.indices.end(), {a, b, c, a, c, d});
  };

  for (int z = 0; z < cells.z; ++z) {
    if (cancelled && cancelled()) return {};
    std::fill(vertexOf.begin() + static_cast<std::ptrdiff_t>((z & 1) * sliceCells),
              vertexOf.begin() + static_cast<std::ptrdiff_t>(((z & 1) + 1) * sliceCells), kNone);
    for (int y = 0; y < cells.y; ++y) {
      for (int x = 0; x < cells.x; ++x) {
        std::array<float, 8> v;
        int mask = 0;
        for (int c = 0; c < 8; ++c) {
          v[c] = grid.at(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1));
          mask |= (v[c] >= level ? 1 : 0) << c;
        }
        if (mask == 0 || mask == 0xff) continue;
        glm::vec3 sum(0.0f);
        int crossings = 0;
        for (const auto& e : kEdges) {
          const bool inA = (mask >> e[0]) & 1, inB = (mask >> e[1]) & 1;
          if (inA == inB) continue;
          const float t = (level - v[e[0]]) / (v[e[1]] - v[e[0]]);
          sum += glm::mix(cornerOffset(e[0]), cornerOffset(e[1]), t);
          ++crossings;
        }
        const glm::vec3 index = glm::vec3(x, y, z) + sum / float(crossings);
        cellIndex(x, y, z) = static_cast<std::uint32_t>(part.positions.size());
        part.positions.push_back(glm::vec3(indexToWorld * glm::vec4(index, 1.0f)));
      }
    }
    // Quads around the grid edges that start at voxel (x, y, z) and whose
    // four cells all exist, now that the cells of z and z-1 are known.
    for (int y = 0; y < cells.y; ++y) {
      for (int x = 0; x < cells.x; ++x) {
        const bool in = grid.at(x, y, z) >= level;
        // Edge along x from voxel (x, y, z): cells (x, y-1..y, z-1..z).
        if (y > 0 && z > 0 && in != (grid.at(x + 1, y, z) >= level))
          quad(cellIndex(x, y - 1, z - 1), cellIndex(x, y, z - 1), cellIndex(x, y, z), cellIndex(x, y - 1, z), !in);
        // Along y: cells (x-1..x, y, z-1..z), ordered in the (z, x) plane.
        if (x > 0 && z > 0 && in != (grid.at(x, y + 1, z) >= level))
          quad(cellIndex(x - 1, y, z - 1), cellIndex(x - 1, y, z), cellIndex(x, y, z), cellIndex(x, y, z - 1), !in);
        // Along z: cells (x-1..x, y-1..y, z) (this slice and the one before
        // have their vertices; the edge runs from slice z to z+1).
        if (x > 0 && y > 0 && z + 1 < n.z && z < cells.z && in != (grid.at(x, y, z + 1) >= level))
          quad(cellIndex(x - 1, y - 1, z), cellIndex(x, y - 1, z), cellIndex(x, y, z), cellIndex(x - 1, y, z), !in);
      }
    }
  }
  part.normals = computeVertexNormals(part.positions, part.indices);
  return part;
}

}  // namespace voxflow
