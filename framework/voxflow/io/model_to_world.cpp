#include "voxflow/io/model_to_world.h"

#include <glm/gtc/matrix_transform.hpp>

namespace voxflow {

glm::dmat4 indexToModelToWorld(const glm::dmat4& indexToWorld, glm::ivec3 dims) {
  // index = model * dims - 0.5
  glm::dmat4 modelToIndex(1.0);
  for (int a = 0; a < 3; ++a) {
    modelToIndex[a][a] = dims[a];
    modelToIndex[3][a] = -0.5;
  }
  return indexToWorld * modelToIndex;
}

nlohmann::json matrixJson(const glm::dmat4& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return rows;
}

glm::mat4 defaultModelToWorld(glm::ivec3 dims, glm::vec3 spacing) {
  const glm::vec3 extent = glm::vec3(dims) * spacing;
  return glm::translate(glm::mat4(1.0f), -0.5f * extent) * glm::scale(glm::mat4(1.0f), extent);
}

glm::dmat4 centredAtOrigin(const glm::dmat4& modelToWorld) {
  glm::dmat4 m = modelToWorld;
  const glm::dvec3 centre = glm::dvec3(modelToWorld * glm::dvec4(0.5, 0.5, 0.5, 1.0));
  m[3] -= glm::dvec4(centre, 0.0);
  return m;
}

}  // namespace voxflow
