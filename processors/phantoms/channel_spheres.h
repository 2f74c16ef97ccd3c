#pragma once
// The multi-channel phantom: a volume of three channels, each holding one
// sphere at a place of its own with a peak value of its own, for the
// multi-channel renderers (MultiChannelRayCaster) and anything that must
// keep channels apart. Tests measure pictures against this geometry: which
// channel should colour a pixel is known from the spheres.
//
// Model space [0,1]^3, x right, y up, larger z nearer in the front view (as
// vessels.h). The default spheres (centre, radius; model units), chosen so
// that 0 and 1 overlap in a lens around x = 0.5 and 2 overlaps both:
//   channel 0  (0.36, 0.42, 0.50)  0.20   peak 200
//   channel 1  (0.64, 0.42, 0.50)  0.20   peak 120
//   channel 2  (0.50, 0.68, 0.50)  0.16   peak 255
// The peaks differ so that a renderer that maps each channel by its own
// range (Volume::channelRange) shows all three alike, and one that used the
// union range would show channel 1 at half strength.
//
// Voxels: uint8, three interleaved channels; channel c is peak_c times the
// coverage of sphere c (a one-voxel partial-volume edge, rasterize.h), 0
// elsewhere. One step; grid and placement as the other phantoms (centred,
// worldSize mm across).
#include <array>

#include "phantoms/shapes.h"
#include "voxflow/data/volume_sequence.h"

namespace voxflow {

struct ChannelSpheresGeometry {
  std::array<Ellipsoid, 3> spheres{Ellipsoid{{0.36f, 0.42f, 0.5f}, glm::vec3(0.20f)},
                                   Ellipsoid{{0.64f, 0.42f, 0.5f}, glm::vec3(0.20f)},
                                   Ellipsoid{{0.50f, 0.68f, 0.5f}, glm::vec3(0.16f)}};
  std::array<float, 3> peaks{200.0f, 120.0f, 255.0f};
  float worldSize = 128.0f;  // mm along each axis
};

// A `size`^3 three-channel uint8 volume of `geometry`, one step.
// Throws std::invalid_argument for size < 8.
VolumeSequence makeChannelSpheres(int size = 128, const ChannelSpheresGeometry& geometry = {});

}  // namespace voxflow
