#include "voxflow/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include "voxflow/json_glm.h"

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
  j = {{"eye", c.eye}, {"center", c.center}, {"up", c.up}, {"fov", c.fovY}, {"near", c.nearPlane}, {"far", c.farPlane}};
}

void from_json(const nlohmann::json& j, Camera& c) {
  Camera d;
  c.eye = j.value("eye", d.eye);
  c.center = j.value("center", d.center);
  c.up = j.value("up", d.up);
  c.fovY = j.value("fov", d.fovY);
  c.nearPlane = j.value("near", d.nearPlane);
  c.farPlane = j.value("far", d.farPlane);
}

}  // namespace voxflow
