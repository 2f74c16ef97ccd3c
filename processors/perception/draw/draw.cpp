#include "perception/draw/draw.h"

#include <algorithm>
#include <cmath>

namespace voxflow::draw {

void blendPixel(Image& image, int x, int y, glm::vec4 c, float coverage) {
  if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) return;
  if (!(coverage > 0.0f)) return;
  coverage = std::min(coverage, 1.0f);
  glm::vec4& dst = image.color(x, y);
  dst = c * coverage + dst * (1.0f - c.a * coverage);
}

void fillRect(Image& image, glm::ivec2 topLeft, glm::ivec2 size, glm::vec4 c) {
  const int x0 = std::max(topLeft.x, 0), y0 = std::max(topLeft.y, 0);
  const int x1 = std::min(topLeft.x + size.x, image.width()), y1 = std::min(topLeft.y + size.y, image.height());
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      glm::vec4& dst = image.color(x, y);
      dst = c + dst * (1.0f - c.a);
    }
}

void strokeRect(Image& image, glm::ivec2 topLeft, glm::ivec2 size, glm::vec4 c, int t) {
  if (size.x <= 0 || size.y <= 0 || t <= 0) return;
  t = std::min({t, (size.x + 1) / 2, (size.y + 1) / 2});
  fillRect(image, topLeft, {size.x, t}, c);
  fillRect(image, {topLeft.x, topLeft.y + size.y - t}, {size.x, t}, c);
  fillRect(image, {topLeft.x, topLeft.y + t}, {t, size.y - 2 * t}, c);
  fillRect(image, {topLeft.x + size.x - t, topLeft.y + t}, {t, size.y - 2 * t}, c);
}

void drawLine(Image& image, glm::vec2 a, glm::vec2 b, glm::vec4 c, float thickness) {
  if (!(thickness > 0.0f)) return;
  const float half = 0.5f * thickness;
  const glm::vec2 d = b - a;
  const float length = glm::length(d);
  // Box-filter estimate of the coverage of each pixel by the line's
  // rectangle: 1 px wide ramps at the sides and (butt) ends.
  const glm::vec2 dir = length > 1e-6f ? d / length : glm::vec2(1.0f, 0.0f);
  const glm::vec2 normal(-dir.y, dir.x);
  const float reach = half + 1.0f;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x) - reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y) - reach)));
  const int x1 = std::min(image.width() - 1, static_cast<int>(std::ceil(std::max(a.x, b.x) + reach)));
  const int y1 = std::min(image.height() - 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + reach)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const glm::vec2 p = glm::vec2(x + 0.5f, y + 0.5f) - a;
      const float along = glm::dot(p, dir);
      const float across = std::abs(glm::dot(p, normal));
      const float side = std::clamp(half + 0.5f - across, 0.0f, 1.0f);
      // A line shorter than a pixel still shows with its length as coverage.
      const float ends = length > 1e-6f
                             ? std::clamp(std::min(along, length - along) + 0.5f, 0.0f, std::min(length, 1.0f))
                             : (std::abs(along) <= 0.5f ? 1.0f : 0.0f);
      const float coverage = std::min(1.0f, side) * ends;
      if (coverage > 0.0f) blendPixel(image, x, y, c, coverage);
    }
}

}  // namespace voxflow::draw
