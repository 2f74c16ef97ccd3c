#pragma once
// The beating heart phantom (the paper's Figs. 4 and 5): two ventricles as
// thick-walled ellipsoidal shells that contract and relax over one cycle,
// inside a torso with lungs, liver and spine for context. Every tissue has
// its own intensity, so a transfer function can pick out any of them.
//
// Model space [0,1]^3: x to the viewer's right (the patient's left, as in a
// radiological front view), y up (head), z towards a viewer in front of the
// chest looking along -z (anterior +z, the spine at small z).
//
// Layout with the defaults (centre; semi-axes; intensity):
//   body    elliptic cylinder along y, (0.5, *, 0.5); x 0.45, z 0.34;   40
//   lungs   (0.27|0.73, 0.60, 0.50); (0.16, 0.26, 0.21);                 12
//   liver   (0.36, 0.22, 0.52); (0.22, 0.11, 0.20);                     120
//   spine   vertebral bodies along y at (0.5, *, 0.24), radius 0.055,  240
//           discs between them                                          70
//   LV      (0.56, 0.54, 0.52); outer (0.13, 0.18, 0.13), inner         180
//           (0.085, 0.13, 0.085) at step 0; cavity = blood               90
//   RV      (0.42, 0.52, 0.57); outer (0.12, 0.15, 0.10), inner         180
//           (0.10, 0.13, 0.08); it lies on the -x side of the LV, the
//           LV's wall replaces it where they meet (the septum)
// Painted in that order, later over earlier, each with a one-voxel
// partial-volume edge.
//
// Motion: contraction(t) = (1 - cos(2 pi t / steps)) / 2 is 0 at step 0
// (end-diastole, largest) and 1 at step steps/2 (end-systole, smallest).
// Outer radii scale by 1 - outerContraction * contraction(t), inner by
// 1 - innerContraction * contraction(t); centres do not move, so the wall
// thickens as the heart contracts. The LV's +x side is free of other
// structures except lung: along +x from the LV centre, blood lies within
// leftVentricleInner(t).radii.x, myocardium out to leftVentricleOuter(t).radii.x.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/volume_sequence.h"
#include "phantoms/shapes.h"

namespace voxflow {

enum class HeartTissue : std::uint8_t { Background, Body, Lung, Liver, Bone, Disc, Blood, Myocardium };
inline constexpr int kHeartTissueCount = 8;

struct HeartGeometry {
  int steps = 8;
  double secondsPerStep = 0.1;  // a 0.8 s cycle, 75 beats per minute
  float worldSize = 360.0f;     // mm per cube edge

  // Ventricles at step 0 (end-diastole).
  Ellipsoid lvOuter{{0.56f, 0.54f, 0.52f}, {0.13f, 0.18f, 0.13f}};
  Ellipsoid lvInner{{0.56f, 0.54f, 0.52f}, {0.085f, 0.13f, 0.085f}};
  Ellipsoid rvOuter{{0.42f, 0.52f, 0.57f}, {0.12f, 0.15f, 0.10f}};
  Ellipsoid rvInner{{0.42f, 0.52f, 0.57f}, {0.10f, 0.13f, 0.08f}};
  float outerContraction = 0.12f;  // fraction of the outer radii lost at end-systole
  float innerContraction = 0.30f;  // fraction of the inner radii lost at end-systole

  // Static context.
  EllipticCylinderY body{{0.5f, 0.5f}, {0.45f, 0.34f}};
  std::array<Ellipsoid, 2> lungs{{{{0.27f, 0.60f, 0.50f}, {0.16f, 0.26f, 0.21f}},
                                  {{0.73f, 0.60f, 0.50f}, {0.16f, 0.26f, 0.21f}}}};
  Ellipsoid liver{{0.36f, 0.22f, 0.52f}, {0.22f, 0.11f, 0.20f}};
  glm::vec2 spineXZ{0.5f, 0.24f};
  float vertebraRadius = 0.055f;
  float vertebraHeight = 0.065f;  // vertebral body; a disc follows each
  float discHeight = 0.02f;

  // Indexed by HeartTissue.
  std::array<std::uint8_t, kHeartTissueCount> intensities{0, 40, 12, 120, 240, 70, 90, 180};

  float contraction(int step) const;
  Ellipsoid leftVentricleOuter(int step) const;
  Ellipsoid leftVentricleInner(int step) const;
  Ellipsoid rightVentricleOuter(int step) const;
  Ellipsoid rightVentricleInner(int step) const;
  std::vector<CylinderY> vertebrae() const;  // bottom to top, filling y in [0,1]
  std::vector<CylinderY> discs() const;

  std::uint8_t intensity(HeartTissue t) const { return intensities[static_cast<int>(t)]; }
  // The tissue painted last at `model` (the one a voxel there shows away from edges).
  HeartTissue tissueAt(glm::vec3 model, int step) const;
};

// A `size`^3 uint8 sequence of geometry.steps volumes, times i*secondsPerStep.
VolumeSequence makeHeart(int size = 128, const HeartGeometry& geometry = {});

}  // namespace voxflow
