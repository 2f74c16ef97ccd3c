#pragma once
// Ports carrying a triangle mesh in world coordinates (data/mesh.h).
#include "voxflow/data/mesh.h"
#include "voxflow/graph/data_port.h"

namespace voxflow {

template <>
struct DataTraits<Mesh> {
  static std::string_view name() { return "Mesh"; }
  static glm::vec3 color() { return {0.85f, 0.6f, 0.25f}; }
};

using MeshInport = DataInport<Mesh>;
using MeshOutport = DataOutport<Mesh>;

}  // namespace voxflow
