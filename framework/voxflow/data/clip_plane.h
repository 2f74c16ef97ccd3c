#pragma once
// A clipping plane in world coordinates, the data of clip-plane ports: the
// ClippingPlane processor makes one and every renderer connected to it (the
// RayCaster's volume, the GeometryRenderer's meshes) cuts by the same plane.
//
// What is kept: the points p with dot(normal, p) >= offset (the side the
// normal points to). `normal` is a unit vector; `offset` a distance in mm.
// As a vec4 (normal, offset) it is exactly the RayCaster's clip_plane.
#include <glm/glm.hpp>

namespace voxflow {

struct ClipPlane {
  glm::vec3 normal{1.0f, 0.0f, 0.0f};
  float offset = 0.0f;

  // The plane through `point` with `normal` (normalised; a zero normal gives +x).
  static ClipPlane throughPoint(glm::vec3 point, glm::vec3 normal) {
    const float length = glm::length(normal);
    const glm::vec3 n = length > 1e-12f ? normal / length : glm::vec3(1.0f, 0.0f, 0.0f);
    return {n, glm::dot(n, point)};
  }
  // > 0 on the kept side, in mm.
  float signedDistance(glm::vec3 p) const { return glm::dot(normal, p) - offset; }
  glm::vec4 asVec4() const { return {normal, offset}; }
};

}  // namespace voxflow
