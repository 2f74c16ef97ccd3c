#pragma once
// The moving golf ball phantom (the paper's Fig. 1): a dimpled sphere that
// rolls along a straight line across the volume, one position per time step.
//
// Coordinates are model space, [0,1]^3 over the grid (x right, y up, z
// towards a viewer who looks along -z). With the defaults the ball centre
// goes from (0.22, 0.38, 0.5) at step 0 to (0.78, 0.62, 0.5) at step 6, i.e.
// (+0.0933, +0.04, 0) per step; its radius is 0.14, so consecutive balls
// overlap (as the paper's edges of preceding/succeeding steps need) and the
// first and last do not. The ball spins about z by `spinPerStep` radians a
// step (it rolls), so its dimple pattern turns as it moves. Inside is
// `intensity`, outside 0, with a one-voxel partial-volume edge.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/volume_sequence.h"

namespace voxflow {

struct GolfBallGeometry {
  int steps = 7;
  glm::vec3 start{0.22f, 0.38f, 0.50f};  // ball centre at step 0
  glm::vec3 end{0.78f, 0.62f, 0.50f};    // ball centre at the last step
  float radius = 0.14f;                  // of the undimpled sphere
  // Dimples: spherical pits centred on rings of constant polar angle about
  // the z axis, ring i at theta = (i + 0.5) * pi / dimpleRings, spaced about
  // pi / dimpleRings apart along each ring (~100 dimples for 9 rings).
  int dimpleRings = 9;
  float dimpleAngularRadius = 0.15f;  // radians: the pit's rim seen from the centre
  float dimpleDepth = 0.08f;          // deepest point below the sphere, times radius
  float spinPerStep = 0.4f;           // radians about +z per step
  std::uint8_t intensity = 200;
  float worldSize = 150.0f;           // mm per cube edge (a 42 mm ball)
  double secondsPerStep = 1.0;

  // Ball centre at `step` (0 .. steps-1), model space.
  glm::vec3 centre(int step) const;
  glm::vec3 offsetPerStep() const;
  // Unit directions (from the ball centre, world-aligned) of the dimple
  // centres at `step`.
  std::vector<glm::vec3> dimpleDirections(int step) const;
  // Signed distance (model units, negative inside) to the dimpled ball at
  // `step`; exact for the sphere, and for the pits near the surface.
  float signedDistance(glm::vec3 model, int step) const;
};

// A `size`^3 uint8 sequence of geometry.steps volumes, times i*secondsPerStep,
// isotropic spacing worldSize/size.
VolumeSequence makeGolfBall(int size = 128, const GolfBallGeometry& geometry = {});

}  // namespace voxflow
