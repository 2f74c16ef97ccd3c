#pragma once
// Ports carrying a clipping plane (data/clip_plane.h) from a ClippingPlane
// to the renderers that cut by it.
#include "voxflow/data/clip_plane.h"
#include "voxflow/graph/data_port.h"

namespace voxflow {

template <>
struct DataTraits<ClipPlane> {
  static std::string_view name() { return "ClipPlane"; }
  static glm::vec3 color() { return {0.9f, 0.3f, 0.3f}; }
};

using ClipPlaneInport = DataInport<ClipPlane>;
using ClipPlaneOutport = DataOutport<ClipPlane>;

}  // namespace voxflow
