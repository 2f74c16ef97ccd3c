#pragma once
// Ports carrying one Volume.
#include "voxflow/data/volume.h"
#include "voxflow/graph/data_port.h"

namespace voxflow {

template <>
struct DataTraits<Volume> {
  static std::string_view name() { return "Volume"; }
  static glm::vec3 color() { return {0.35f, 0.55f, 0.95f}; }
};

using VolumeInport = DataInport<Volume>;
using VolumeOutport = DataOutport<Volume>;

}  // namespace voxflow
