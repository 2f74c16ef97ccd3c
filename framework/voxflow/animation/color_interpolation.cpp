#include "voxflow/animation/color_interpolation.h"

#include <algorithm>
#include <cmath>

namespace voxflow::animation {

// The sRGB transfer function (IEC 61966-2-1).
float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float c) {
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

glm::vec4 blendColors(const std::array<glm::vec4, 4>& colors, const std::array<double, 4>& weights) {
  glm::dvec4 sum(0.0);
  for (std::size_t k = 0; k < 4; ++k) {
    if (weights[k] == 0.0) continue;
    const glm::vec4& c = colors[k];
    sum += weights[k] * glm::dvec4(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), c.a);
  }
  glm::vec4 out;
  for (int i = 0; i < 3; ++i) out[i] = linearToSrgb(std::clamp(static_cast<float>(sum[i]), 0.0f, 1.0f));
  out.a = std::clamp(static_cast<float>(sum.a), 0.0f, 1.0f);
  return out;
}

}  // namespace voxflow::animation
