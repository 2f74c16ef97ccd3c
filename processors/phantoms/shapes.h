#pragma once
// The analytic shapes the phantoms are built from, each with a signed
// distance in model space (negative inside) and a bounding box. The phantom
// geometry structs are made of these, so a test can ask the same shape the
// generator painted whether a point is inside.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace voxflow {

// An axis-aligned box in model space [0,1]^3.
struct ModelBox {
  glm::vec3 lo{0.0f};
  glm::vec3 hi{0.0f};
  ModelBox unite(const ModelBox& o) const { return {glm::min(lo, o.lo), glm::max(hi, o.hi)}; }
};

struct Ellipsoid {
  glm::vec3 centre{0.5f};
  glm::vec3 radii{0.1f};

  // First-order distance f/|grad f| of f = |q/r| - 1: exact for spheres,
  // accurate near the surface of an ellipsoid (where the partial-volume edge
  // is drawn); the sign is exact everywhere.
  float signedDistance(glm::vec3 p) const {
    const glm::vec3 q = p - centre;
    const float k = glm::length(q / radii);
    const float g = glm::length(q / (radii * radii));
    if (g < 1e-12f) return -std::min({radii.x, radii.y, radii.z});
    return (k - 1.0f) * k / g;
  }
  ModelBox bounds() const { return {centre - radii, centre + radii}; }
  Ellipsoid scaled(float s) const { return {centre, radii * s}; }
};

// A tube of constant radius around the segment a-b with round ends.
struct Capsule {
  glm::vec3 a{0.0f};
  glm::vec3 b{0.0f};
  float radius = 0.0f;

  float signedDistance(glm::vec3 p) const {
    const glm::vec3 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * ab)) - radius;
  }
  ModelBox bounds() const { return {glm::min(a, b) - radius, glm::max(a, b) + radius}; }
};

// A cylinder along y with elliptical cross-section in x-z, unbounded in y
// (a torso that runs out of the volume at top and bottom).
struct EllipticCylinderY {
  glm::vec2 centreXZ{0.5f};
  glm::vec2 radiiXZ{0.4f};

  float signedDistance(glm::vec3 p) const {
    const glm::vec2 q = glm::vec2(p.x, p.z) - centreXZ;
    const float k = glm::length(q / radiiXZ);
    const float g = glm::length(q / (radiiXZ * radiiXZ));
    if (g < 1e-12f) return -std::min(radiiXZ.x, radiiXZ.y);
    return (k - 1.0f) * k / g;
  }
  ModelBox bounds() const {
    return {{centreXZ.x - radiiXZ.x, 0.0f, centreXZ.y - radiiXZ.y},
            {centreXZ.x + radiiXZ.x, 1.0f, centreXZ.y + radiiXZ.y}};
  }
};

// A short round cylinder along y (a vertebral body, an intervertebral disc).
struct CylinderY {
  glm::vec3 centre{0.5f};
  float radius = 0.05f;
  float halfHeight = 0.03f;

  float signedDistance(glm::vec3 p) const {
    const glm::vec2 d(glm::length(glm::vec2(p.x - centre.x, p.z - centre.z)) - radius,
                      std::fabs(p.y - centre.y) - halfHeight);
    return std::min(std::max(d.x, d.y), 0.0f) + glm::length(glm::max(d, glm::vec2(0.0f)));
  }
  ModelBox bounds() const {
    return {centre - glm::vec3(radius, halfHeight, radius), centre + glm::vec3(radius, halfHeight, radius)};
  }
};

}  // namespace voxflow
