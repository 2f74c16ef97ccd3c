#pragma once
// Ports carrying the time steps of a time-varying volume.
#include "voxflow/data/volume_sequence.h"
#include "voxflow/graph/data_port.h"

namespace voxflow {

template <>
struct DataTraits<VolumeSequence> {
  static std::string_view name() { return "VolumeSequence"; }
  static glm::vec3 color() { return {0.55f, 0.35f, 0.95f}; }
};

using VolumeSequenceInport = DataInport<VolumeSequence>;
using VolumeSequenceOutport = DataOutport<VolumeSequence>;

}  // namespace voxflow
