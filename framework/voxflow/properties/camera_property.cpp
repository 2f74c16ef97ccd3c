#include "voxflow/properties/camera_property.h"

#include <cmath>
#include <sstream>

#include <glm/gtc/quaternion.hpp>

#include "voxflow/graph/event.h"
#include "voxflow/properties/property_visitor.h"

namespace voxflow {
namespace {

// A point of the view on the virtual trackball sphere (Shoemake's arcball).
glm::vec3 onBall(glm::vec2 n) {
  glm::vec2 p(2.0f * n.x - 1.0f, 1.0f - 2.0f * n.y);
  float d = glm::dot(p, p);
  if (d > 1.0f) return glm::vec3(p / std::sqrt(d), 0.0f);
  return glm::vec3(p, std::sqrt(1.0f - d));
}

}  // namespace

void CameraProperty::rotate(glm::vec2 from, glm::vec2 to) {
  const glm::vec3 a = onBall(from), b = onBall(to);
  const glm::vec3 axisView = glm::cross(a, b);
  if (glm::length(axisView) < 1e-6f) return;
  const float angle = std::acos(glm::clamp(glm::dot(a, b), -1.0f, 1.0f)) * 2.0f;
  Camera c = get();
  const glm::vec3 f = c.forward(), r = c.right(), u = glm::cross(r, f);
  // View space (x right, y up, z towards the viewer) to world.
  const glm::vec3 axis = glm::normalize(axisView.x * r + axisView.y * u - axisView.z * f);
  const glm::quat q = glm::angleAxis(-angle, axis);
  c.eye = c.center + q * (c.eye - c.center);
  c.up = glm::normalize(q * u);
  set(c);
}

void CameraProperty::pan(glm::vec2 delta) {
  Camera c = get();
  const float distance = glm::length(c.eye - c.center);
  const float height = 2.0f * distance * std::tan(glm::radians(c.fovY) * 0.5f);
  const glm::vec3 f = c.forward(), r = c.right(), u = glm::cross(r, f);
  const glm::vec3 shift = (-delta.x * r + delta.y * u) * height;
  c.eye += shift;
  c.center += shift;
  set(c);
}

void CameraProperty::zoom(float factor) {
  Camera c = get();
  const glm::vec3 offset = c.eye - c.center;
  const float distance = glm::length(offset) * factor;
  if (distance < 1e-3f) return;
  c.eye = c.center + glm::normalize(offset) * distance;
  set(c);
}

void CameraProperty::handleEvent(Event& event) {
  auto* mouse = dynamic_cast<MouseEvent*>(&event);
  if (!mouse) return;
  const glm::vec2 p = mouse->normalizedPosition();
  using A = MouseEvent::Action;
  switch (mouse->action()) {
    case A::Press:
      if (mouse->button() == MouseButton::Left)
        drag_ = (mouse->modifiers() & Shift) ? Drag::Pan : Drag::Rotate;
      else if (mouse->button() == MouseButton::Right) drag_ = Drag::Pan;
      else if (mouse->button() == MouseButton::Middle) drag_ = Drag::Zoom;
      last_ = p;
      if (drag_ != Drag::None) event.markHandled();
      break;
    case A::Move:
      if (drag_ == Drag::None) return;
      if (drag_ == Drag::Rotate) rotate(last_, p);
      if (drag_ == Drag::Pan) pan(p - last_);
      if (drag_ == Drag::Zoom) zoom(std::exp(2.0f * (p.y - last_.y)));
      last_ = p;
      event.markHandled();
      break;
    case A::Release:
      if (drag_ != Drag::None) event.markHandled();
      drag_ = Drag::None;
      break;
    case A::Wheel:
      zoom(std::pow(0.9f, mouse->wheelDelta()));
      event.markHandled();
      break;
  }
}

std::optional<std::string> CameraProperty::valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                                         Camera& out) const {
  if (!j.is_object()) return "expected a camera object {\"eye\", \"center\", \"up\", \"fov\"}, got " + jsonTypeName(j);
  try {
    out = j.get<Camera>();
  } catch (const nlohmann::json::exception& e) {
    // "[json.exception.type_error.302] \"eye\": ..." without the bracket.
    std::string what = e.what();
    if (auto pos = what.find("] "); what.starts_with("[json.exception") && pos != std::string::npos)
      what = what.substr(pos + 2);
    return "malformed camera: " + what;
  }
  return std::nullopt;
}

namespace {

// Coordinates, near and far beyond this (a million metres, in millimetres)
// are refused: the checks below square lengths in float, and 1e30 would
// overflow to infinity and be misreported as a degenerate view.
constexpr float kCameraLimit = 1e9f;

std::optional<std::string> outOfReach(const char* name, glm::vec3 v) {
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(v[i]) <= kCameraLimit)) {  // NaN fails too
      std::ostringstream s;
      s << "camera " << name << " [" << v.x << ", " << v.y << ", " << v.z << "] is out of reach: coordinates must be "
        << "finite and within +-" << kCameraLimit;
      return s.str();
    }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> CameraProperty::check(const Camera& c) const {
  if (auto err = outOfReach("eye", c.eye)) return err;
  if (auto err = outOfReach("center", c.center)) return err;
  if (auto err = outOfReach("up", c.up)) return err;
  if (glm::length(c.eye - c.center) < 1e-6f) return "camera eye and center coincide";
  if (glm::length(c.up) < 1e-6f) return "camera up vector is zero";
  if (glm::length(glm::cross(c.forward(), glm::normalize(c.up))) < 1e-6f)
    return "camera up vector is parallel to the view direction";
  if (!(c.fovY > 0.0f && c.fovY < 180.0f)) return "camera field of view must lie in (0, 180) degrees";
  if (!(c.nearPlane > 0.0f && c.farPlane > c.nearPlane)) return "camera needs 0 < near < far";
  if (!(c.farPlane <= kCameraLimit)) return "camera far plane must be finite and at most 1e+09";
  return std::nullopt;
}

void CameraProperty::accept(PropertyVisitor& v) { v.visit(*this); }

}  // namespace voxflow
