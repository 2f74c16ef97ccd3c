#include "core/volume_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace voxflow::python {

glm::dmat4 indexToWorld(const glm::mat4& modelToWorld, glm::ivec3 dims) {
  // model = (index + 0.5) / dims
  glm::dmat4 indexToModel(1.0);
  for (int a = 0; a < 3; ++a) {
    indexToModel[a][a] = 1.0 / dims[a];
    indexToModel[3][a] = 0.5 / dims[a];
  }
  return glm::dmat4(modelToWorld) * indexToModel;
}

VolumeGeometry geometryOf(const glm::mat4& modelToWorld, glm::ivec3 dims) {
  const glm::dmat4 m = indexToWorld(modelToWorld, dims);
  VolumeGeometry g;
  g.origin = glm::dvec3(m[3]);
  for (int a = 0; a < 3; ++a) {
    const glm::dvec3 axis(m[a]);
    g.spacing[a] = glm::length(axis);
    g.direction[a] = g.spacing[a] > 0.0 ? axis / g.spacing[a] : axis;
  }
  return g;
}

glm::mat4 modelToWorldOf(const VolumeGeometry& g, glm::ivec3 dims) {
  glm::dmat4 indexToWorld(1.0);
  for (int a = 0; a < 3; ++a) indexToWorld[a] = glm::dvec4(g.direction[a] * g.spacing[a], 0.0);
  indexToWorld[3] = glm::dvec4(g.origin, 1.0);
  // index = model * dims - 0.5
  glm::dmat4 modelToIndex(1.0);
  for (int a = 0; a < 3; ++a) {
    modelToIndex[a][a] = dims[a];
    modelToIndex[3][a] = -0.5;
  }
  return glm::mat4(indexToWorld * modelToIndex);
}

std::string orientationCode(const glm::dmat3& direction) {
  static constexpr std::array<std::array<char, 2>, 3> letters{{{'L', 'R'}, {'P', 'A'}, {'S', 'I'}}};
  std::array<int, 3> perm{0, 1, 2}, best = perm;
  double bestScore = -1.0;
  do {  // voxel axis a -> world axis perm[a]
    double score = 0.0;
    for (int a = 0; a < 3; ++a) score += std::fabs(direction[a][perm[a]]);
    if (score > bestScore + 1e-12) {
      bestScore = score;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  std::string code;
  for (int a = 0; a < 3; ++a) code += letters[best[a]][direction[a][best[a]] >= 0.0 ? 0 : 1];
  return code;
}

std::optional<std::string> whySpacingDisagrees(glm::vec3 spacing, const glm::mat4& modelToWorld, glm::ivec3 dims) {
  const glm::dvec3 implied = geometryOf(modelToWorld, dims).spacing;
  for (int a = 0; a < 3; ++a) {
    const double s = spacing[a];
    if (!(std::fabs(implied[a] - s) <= 1e-4 * std::max(std::fabs(s), std::fabs(implied[a]))))
      return "spacing " + vectorText(glm::dvec3(spacing)) + " disagrees with model_to_world, whose axes make the voxels " +
             vectorText(implied) + " mm apart (axis length / shape); give one of them, or both alike";
  }
  return std::nullopt;
}

std::string vectorText(const glm::dvec3& v) {
  std::string s = "(";
  for (int a = 0; a < 3; ++a) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v[a] == 0.0 ? 0.0 : v[a]);  // no "-0"
    s += (a ? ", " : "") + std::string(buf);
  }
  return s + ")";
}

}  // namespace voxflow::python
