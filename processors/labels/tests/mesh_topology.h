#pragma once
// The topology of a mesh part, for the labels module's tests: whether it is
// closed (every edge in exactly two triangles) and its Euler characteristic
// V - E + F (2 for a closed surface of a ball).
#include <cstdint>
#include <map>
#include <utility>

#include "voxflow/data/mesh.h"

namespace voxflow::test {

struct Topology {
  std::size_t vertices = 0, edges = 0, faces = 0;
  bool everyEdgeInTwoFaces = true;
  long euler() const { return static_cast<long>(vertices) - static_cast<long>(edges) + static_cast<long>(faces); }
};

inline Topology topologyOf(const MeshPart& part) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      std::uint32_t a = part.indices[t + e], b = part.indices[t + (e + 1) % 3];
      if (a > b) std::swap(a, b);
      ++edges[{a, b}];
    }
  Topology topo;
  topo.vertices = part.positions.size();
  topo.edges = edges.size();
  topo.faces = part.triangleCount();
  for (const auto& [edge, count] : edges) topo.everyEdgeInTwoFaces &= count == 2;
  return topo;
}

}  // namespace voxflow::test
