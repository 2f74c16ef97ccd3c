#include "voxflow/data/volume_checks.h"

#include <cmath>
#include <sstream>

namespace voxflow {
namespace {

std::string matrixText(const glm::mat4& m) {
  std::ostringstream s;
  s << "[";
  for (int r = 0; r < 4; ++r) {
    s << (r ? "; " : "");
    for (int c = 0; c < 4; ++c) s << (c ? " " : "") << m[c][r];
  }
  s << "]";
  return s.str();
}

}  // namespace

std::optional<std::string> whyNotPlacement(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return "model-to-world " + matrixText(m) + " holds a value that is not finite";
  if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
    return "model-to-world " + matrixText(m) + " is not affine (its last row must be 0 0 0 1)";
  for (int c = 0; c < 3; ++c) {
    const double length = glm::length(glm::dvec3(glm::vec3(m[c])));
    if (!(length <= kMaxWorldCoordinate))
      return "model-to-world " + matrixText(m) + " makes axis " + std::to_string(c) + " " + std::to_string(length) +
             " mm long, more than the 1e9 mm a view can frame";
  }
  for (int r = 0; r < 3; ++r)
    if (!(std::fabs(m[3][r]) <= kMaxWorldCoordinate))
      return "model-to-world " + matrixText(m) + " places the volume beyond 1e9 mm";
  const double det = glm::determinant(glm::dmat3(glm::mat3(m)));
  if (!(std::fabs(det) > 0.0) || !std::isfinite(det))
    return "model-to-world " + matrixText(m) + " is degenerate (determinant 0): it places the volume nowhere";
  return std::nullopt;
}

std::optional<std::string> whyNotDataRange(glm::dvec2 range) {
  if (!std::isfinite(range.x) || !std::isfinite(range.y))
    return "data range (" + std::to_string(range.x) + ", " + std::to_string(range.y) + ") is not finite";
  if (range.x > range.y)
    return "data range (" + std::to_string(range.x) + ", " + std::to_string(range.y) + ") runs backwards (low above high)";
  return std::nullopt;
}

}  // namespace voxflow
