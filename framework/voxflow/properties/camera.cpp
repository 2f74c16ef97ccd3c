#include "voxflow/properties/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include "voxflow/properties/json_glm.h"

namespace voxflow {

glm::mat4 Camera::view() const { return glm::lookAt(eye, center, up); }

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fovY), aspect, nearPlane, farPlane);
}

glm::vec3 Camera::rayDirection(glm::vec2 p, float aspect) const {
  const float t = std::tan(glm::radians(fovY) * 0.5f);
  const glm::vec3 f = forward();
  const glm::vec3 r = right();
  const glm::vec3 u = glm::cross(r, f);
  const float x = (2.0f * p.x - 1.0f) * t * aspect;
  const float y = (1.0f - 2.0f * p.y) * t;
  return glm::normalize(f + x * r + y * u);
}

void Camera::fit(glm::vec3 sphereCenter, float radius) {
  const glm::vec3 dir = glm::normalize(eye - center);
  center = sphereCenter;
  const float distance = radius / std::sin(glm::radians(fovY) * 0.5f);
  eye = center + dir * distance;
}

void to_json(nlohmann::json& j, const Camera& c) {
  j = {{"eye", c.eye}, {"center", c.center}, {"up", c.up}, {"fov", jsonNumber(c.fovY)}, {"near", jsonNumber(c.nearPlane)}, {"far", jsonNumber(c.farPlane)}};
}

void from_json(const nlohmann::json& j, Camera& c) {
  // Strict numbers (json_number.h): "fov": 1e39 is an error, not infinity.
  // A message names the key: "eye": element 2: ...
  auto fail = [&](const char* key, const std::string& what) {
    throw nlohmann::json::type_error::create(302, std::string("\"") + key + "\": " + what, &j);
  };
  auto number = [&](const char* key, float fallback) {
    if (!j.contains(key)) return fallback;
    float v = 0.0f;
    if (auto err = numberFromJson<float>(j[key], v)) fail(key, *err);
    return v;
  };
  auto vector = [&](const char* key, glm::vec3 fallback) {
    if (!j.contains(key)) return fallback;
    const auto& a = j[key];
    if (!a.is_array() || a.size() != 3) fail(key, "expected an array of 3 numbers, got " + jsonTypeName(a));
    glm::vec3 v;
    for (int i = 0; i < 3; ++i)
      if (auto err = numberFromJson<float>(a[i], v[i])) fail(key, "element " + std::to_string(i) + ": " + *err);
    return v;
  };
  Camera d;
  c.eye = vector("eye", d.eye);
  c.center = vector("center", d.center);
  c.up = vector("up", d.up);
  c.fovY = number("fov", d.fovY);
  c.nearPlane = number("near", d.nearPlane);
  c.farPlane = number("far", d.farPlane);
}

}  // namespace voxflow
