#pragma once
// Cameras move by orbit, not by eye position: a camera is split into its
// focal point, its distance from it and its orientation (a unit quaternion
// of the right/up/back frame). The orientation turns by spherical linear
// interpolation (linear keys) or Squad (Catmull-Rom keys, smooth through the
// keys), so the eye keeps on a sphere about the focal point instead of
// cutting through the object; the distance is blended logarithmically (a
// zoom from 100 to 400 mm passes 200 mm half-way); the focal point, field of
// view and clipping distances linearly.
#include <array>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "voxflow/animation/key.h"
#include "voxflow/properties/camera.h"

namespace voxflow::animation {

struct Orbit {
  glm::dvec3 focalPoint{0.0};
  double logDistance = 0.0;
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // maps camera axes (x right, y up, z back) to world
  double fovY = 30.0;
  double nearPlane = 1.0;
  double farPlane = 5000.0;
};

Orbit toOrbit(const Camera& camera);
Camera fromOrbit(const Orbit& orbit);

// The camera between keys c1 and c2 at fraction u; c0 and c3 are the keys
// before and after (repeat c1 or c2 at the ends), used by Catmull-Rom.
Camera interpolateCameras(const std::array<Camera, 4>& cameras, Interpolation interpolation, double u);

}  // namespace voxflow::animation
