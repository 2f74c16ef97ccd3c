#pragma once
// A pinhole camera in world coordinates (millimetres for medical data).
#include <nlohmann/json.hpp>
#include <glm/glm.hpp>

namespace voxflow {

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 400.0f};
  glm::vec3 center{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovY = 30.0f;  // degrees
  float nearPlane = 1.0f;
  float farPlane = 5000.0f;

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  glm::vec3 forward() const { return glm::normalize(center - eye); }
  glm::vec3 right() const { return glm::normalize(glm::cross(forward(), up)); }
  // The eye ray through a point of the image, (0,0) top-left, (1,1) bottom-right.
  glm::vec3 rayDirection(glm::vec2 normalizedPosition, float aspect) const;
  // Moves the eye along the view direction so a sphere of `radius` around
  // `center` fills the view.
  void fit(glm::vec3 sphereCenter, float radius);

  bool operator==(const Camera&) const = default;
};

void to_json(nlohmann::json& j, const Camera& c);
// Throws nlohmann::json::exception on malformed input.
void from_json(const nlohmann::json& j, Camera& c);

}  // namespace voxflow
