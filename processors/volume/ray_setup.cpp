#include "volume/ray_setup.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_inverse.hpp>

namespace voxflow::ray_setup {
namespace {

glm::mat3 linearPart(const glm::mat4& m) { return glm::mat3(m); }

}  // namespace

glm::vec2 depthRange(const Camera& camera, const glm::mat4& modelToWorld) {
  const glm::vec3 centre = glm::vec3(modelToWorld * glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  const glm::mat3 a = linearPart(modelToWorld);
  float radius = 0.0f;
  for (const glm::vec3 diagonal : {glm::vec3(1, 1, 1), glm::vec3(-1, 1, 1), glm::vec3(1, -1, 1), glm::vec3(1, 1, -1)})
    radius = std::max(radius, 0.5f * glm::length(a * diagonal));
  const float distance = glm::length(camera.eye - centre);
  const float nearDistance = std::max(distance - radius, camera.nearPlane);
  float farDistance = distance + radius;
  if (!(farDistance > nearDistance)) farDistance = nearDistance + std::max(2.0f * radius, 1.0f);
  return {nearDistance, farDistance};
}

float stepLength(const glm::mat4& modelToWorld, glm::ivec3 dims, float samplingRate) {
  const glm::mat3 a = linearPart(modelToWorld);
  float voxel = std::numeric_limits<float>::max();
  for (int i = 0; i < 3; ++i) voxel = std::min(voxel, glm::length(a[i]) / static_cast<float>(std::max(dims[i], 1)));
  return voxel / std::max(samplingRate, 1e-3f);
}

glm::mat3 gradientToWorldMatrix(const glm::mat4& modelToWorld, glm::ivec3 dims) {
  glm::mat3 scale(0.0f);
  for (int i = 0; i < 3; ++i) scale[i][i] = 0.5f * static_cast<float>(dims[i]);
  return glm::inverseTranspose(linearPart(modelToWorld)) * scale;
}

void setCameraUniforms(const gl::Program& p, const Camera& camera, glm::ivec2 size, const glm::mat4& modelToWorld,
                       glm::vec2 range) {
  const float aspect = static_cast<float>(size.x) / static_cast<float>(size.y);
  const float tanHalf = std::tan(glm::radians(camera.fovY) * 0.5f);
  const glm::vec3 forward = camera.forward();
  const glm::vec3 right = camera.right();
  const glm::vec3 up = glm::cross(right, forward);
  p.setUniform("eye", camera.eye);
  p.setUniform("camForward", forward);
  p.setUniform("camRight", right);
  p.setUniform("camUp", up);
  p.setUniform("tanHalfFov", glm::vec2(tanHalf * aspect, tanHalf));
  p.setUniform("nearFarPlane", glm::vec2(camera.nearPlane, camera.farPlane));
  p.setUniform("worldToModel", glm::inverse(modelToWorld));
  p.setUniform("depthRange", range);
}

}  // namespace voxflow::ray_setup
