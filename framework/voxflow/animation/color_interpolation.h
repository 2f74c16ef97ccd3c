#pragma once
// Colours blend in linear RGB: property colours are sRGB-encoded (what a
// colour picker shows and a PNG stores), and a mix of sRGB values is darker
// than the mix of the light. Alpha is blended as it is.
#include <array>

#include <glm/glm.hpp>

namespace voxflow::animation {

float srgbToLinear(float c);
float linearToSrgb(float c);

// Blends RGBA colours (sRGB, components in [0,1]) with `weights` in linear
// light; the result is clamped to [0,1] (Catmull-Rom weights can overshoot).
glm::vec4 blendColors(const std::array<glm::vec4, 4>& colors, const std::array<double, 4>& weights);

}  // namespace voxflow::animation
