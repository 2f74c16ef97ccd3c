#include "voxflow/animation/camera_interpolation.h"

#include <algorithm>
#include <cmath>

#include "voxflow/animation/interpolation.h"

namespace voxflow::animation {
namespace {

// Quaternion logarithm and exponential of unit quaternions (pure imaginary
// log), for Squad's inner control points.
glm::dquat quatLog(const glm::dquat& q) {
  const glm::dvec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-12) return {0.0, 0.0, 0.0, 0.0};
  const double angle = std::atan2(s, q.w);
  const glm::dvec3 axis = v * (angle / s);
  return {0.0, axis.x, axis.y, axis.z};
}

glm::dquat quatExp(const glm::dquat& q) {
  const glm::dvec3 v(q.x, q.y, q.z);
  const double angle = glm::length(v);
  if (angle < 1e-12) return {1.0, 0.0, 0.0, 0.0};
  const glm::dvec3 axis = v * (std::sin(angle) / angle);
  return {std::cos(angle), axis.x, axis.y, axis.z};
}

// The same rotation on the side of `reference` (q and -q are one rotation;
// the shorter arc is the one whose dot product is positive).
glm::dquat nearTo(const glm::dquat& reference, glm::dquat q) {
  return glm::dot(reference, q) < 0.0 ? -q : q;
}

glm::dquat slerp(const glm::dquat& a, const glm::dquat& b, double u) {
  return glm::normalize(glm::slerp(a, nearTo(a, b), u));
}

// Squad's control point at q (Shoemake): makes the curve's tangent at q
// continuous between the segments before and after it.
glm::dquat squadControl(const glm::dquat& prev, const glm::dquat& q, const glm::dquat& next) {
  const glm::dquat inv = glm::inverse(q);
  const glm::dquat a = quatLog(inv * next), b = quatLog(inv * prev);
  const glm::dquat sum{0.0, -(a.x + b.x) * 0.25, -(a.y + b.y) * 0.25, -(a.z + b.z) * 0.25};
  return glm::normalize(q * quatExp(sum));
}

}  // namespace

Orbit toOrbit(const Camera& camera) {
  Orbit o;
  o.focalPoint = camera.center;
  const glm::dvec3 eye(camera.eye), center(camera.center);
  const double distance = std::max(glm::length(center - eye), 1e-9);
  o.logDistance = std::log(distance);
  const glm::dvec3 forward = (center - eye) / distance;
  glm::dvec3 right = glm::cross(forward, glm::dvec3(camera.up));
  // An up along the view direction has no right vector: pick any perpendicular.
  if (glm::length(right) < 1e-9) right = glm::cross(forward, std::abs(forward.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
  right = glm::normalize(right);
  const glm::dvec3 up = glm::cross(right, forward);
  o.orientation = glm::normalize(glm::quat_cast(glm::dmat3(right, up, -forward)));
  o.fovY = camera.fovY;
  o.nearPlane = camera.nearPlane;
  o.farPlane = camera.farPlane;
  return o;
}

Camera fromOrbit(const Orbit& o) {
  const glm::dmat3 frame = glm::mat3_cast(glm::normalize(o.orientation));
  const glm::dvec3 back = frame[2];
  Camera c;
  c.center = glm::vec3(o.focalPoint);
  c.eye = glm::vec3(o.focalPoint + back * std::exp(o.logDistance));
  c.up = glm::vec3(frame[1]);
  c.fovY = static_cast<float>(o.fovY);
  c.nearPlane = static_cast<float>(o.nearPlane);
  c.farPlane = static_cast<float>(o.farPlane);
  return c;
}

Camera interpolateCameras(const std::array<Camera, 4>& cameras, Interpolation interpolation, double u) {
  if (interpolation == Interpolation::Step) return cameras[1];
  std::array<Orbit, 4> o;
  for (std::size_t k = 0; k < 4; ++k) o[k] = toOrbit(cameras[k]);
  // Every orientation on the side of its predecessor, so no segment takes the long way.
  for (std::size_t k = 1; k < 4; ++k) o[k].orientation = nearTo(o[k - 1].orientation, o[k].orientation);
  const auto w = interpolationWeights(interpolation, u);
  Orbit out;
  out.focalPoint = glm::dvec3(0.0);
  out.logDistance = out.fovY = out.nearPlane = out.farPlane = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    out.focalPoint += w[k] * o[k].focalPoint;
    out.logDistance += w[k] * o[k].logDistance;
    out.fovY += w[k] * o[k].fovY;
    out.nearPlane += w[k] * o[k].nearPlane;
    out.farPlane += w[k] * o[k].farPlane;
  }
  if (interpolation == Interpolation::Linear) {
    out.orientation = slerp(o[1].orientation, o[2].orientation, u);
  } else {
    const glm::dquat s1 = squadControl(o[0].orientation, o[1].orientation, o[2].orientation);
    const glm::dquat s2 = squadControl(o[1].orientation, o[2].orientation, o[3].orientation);
    out.orientation = slerp(slerp(o[1].orientation, o[2].orientation, u), slerp(s1, s2, u), 2.0 * u * (1.0 - u));
  }
  // Catmull-Rom may overshoot the clipping distances and field of view: keep them valid.
  out.fovY = std::clamp(out.fovY, 1.0, 179.0);
  out.nearPlane = std::max(out.nearPlane, 1e-4);
  out.farPlane = std::max(out.farPlane, out.nearPlane * 1.001);
  return fromOrbit(out);
}

}  // namespace voxflow::animation
