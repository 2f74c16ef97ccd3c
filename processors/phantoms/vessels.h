#pragma once
// The angiography phantom (the paper's Figs. 2, 3 and 6): a tree of bright
// tubes on a dark background, branching through depth, where vessels at
// clearly different depths overlap in the front view.
//
// Model space [0,1]^3, x right, y up. "Front view" = looking along -z from
// an eye on the +z side (image x = model x, image y = model y): LARGER z IS
// NEARER. Viewed along +z (from the -z side) every depth order reverses.
//
// The default tree (segment index: start -> end, radius; model units):
//   0 trunk          (0.50,0.04,0.50) -> (0.50,0.30,0.50)  0.040
//   1 left root      (0.50,0.30,0.50) -> (0.30,0.45,0.76)  0.028
//   2 left   (near)  (0.30,0.45,0.76) -> (0.30,0.96,0.76)  0.024
//   3 middle root    (0.50,0.30,0.50) -> (0.50,0.48,0.50)  0.030
//   4 middle (mid)   (0.50,0.48,0.50) -> (0.50,0.96,0.50)  0.026
//   5 right root     (0.50,0.30,0.50) -> (0.70,0.45,0.24)  0.026
//   6 right  (far)   (0.70,0.45,0.24) -> (0.70,0.96,0.24)  0.022
//   7 front crossing (0.30,0.58,0.76) -> (0.88,0.60,0.88)  0.016  in front of 4 and 6
//   8 back crossing  (0.70,0.82,0.24) -> (0.22,0.88,0.10)  0.014  behind 4 and 2
//   9 middle twig    (0.50,0.76,0.50) -> (0.60,0.90,0.66)  0.012  in front of 8
//  10 low branch     (0.50,0.18,0.50) -> (0.28,0.10,0.62)  0.014
//
// The cross-hair probe: the image row y = 0.70 crosses exactly three
// vessels, left at x 0.30 (z 0.76, nearest), middle at x 0.50 (z 0.50) and
// right at x 0.70 (z 0.24, farthest) - see depthProbes(). Where vessels cross
// in the front view is computed by frontViewOverlaps() (e.g. at
// (0.50, 0.587) segment 7 at z 0.80 hides segment 4 at z 0.50).
//
// Voxels: `intensity` inside a tube, 0 outside, one-voxel partial-volume edge.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/volume_sequence.h"

namespace voxflow {

struct VesselSegment {
  std::string name;
  glm::vec3 start{0.0f};  // model space
  glm::vec3 end{0.0f};
  float radius = 0.0f;    // model units
  int parent = -1;        // index of the segment it branches from (-1: root)
};

// Where a vessel's centre line crosses an image row of the front view.
struct VesselDepthProbe {
  int segment = -1;
  glm::vec2 frontXY{0.0f};  // image position = model (x, y)
  float z = 0.0f;           // depth coordinate there (larger is nearer)
  float radius = 0.0f;
};

// Two centre lines crossing in the front view; `front` is the nearer (larger z).
struct VesselOverlap {
  int front = -1;
  int back = -1;
  glm::vec2 frontXY{0.0f};
  float frontZ = 0.0f;
  float backZ = 0.0f;
};

std::vector<VesselSegment> defaultVesselTree();

struct VesselGeometry {
  std::vector<VesselSegment> segments = defaultVesselTree();
  std::uint8_t intensity = 220;
  float worldSize = 120.0f;  // mm per cube edge
  float probeRowY = 0.70f;   // the row that depthProbes() looks along

  // Centre-line crossings of image row `y` (default probeRowY), sorted by x.
  std::vector<VesselDepthProbe> depthProbes(float y) const;
  std::vector<VesselDepthProbe> depthProbes() const { return depthProbes(probeRowY); }
  // Pairs of segments, not joined to each other, whose centre lines cross in
  // the front view.
  std::vector<VesselOverlap> frontViewOverlaps() const;
  // Distance (model units, negative inside) to the nearest tube.
  float signedDistance(glm::vec3 model) const;
};

// A `size`^3 uint8 volume as a one-step sequence (time 0).
VolumeSequence makeVessels(int size = 128, const VesselGeometry& geometry = {});

}  // namespace voxflow
