#pragma once
// Ports carrying what a DepthCrosshair measured under its lines
// (CrosshairDepths, voxflow/data/crosshair_depths.h) to overlays that print it.
#include "voxflow/data/crosshair_depths.h"
#include "voxflow/graph/data_port.h"

namespace voxflow {

template <>
struct DataTraits<CrosshairDepths> {
  static std::string_view name() { return "CrosshairDepths"; }
  static glm::vec3 color() { return {0.9f, 0.45f, 0.3f}; }
};

using CrosshairDepthsInport = DataInport<CrosshairDepths>;
using CrosshairDepthsOutport = DataOutport<CrosshairDepths>;

}  // namespace voxflow
