#include "voxflow/data/empty_space.h"

#include <algorithm>
#include <cmath>

namespace voxflow {
namespace {

constexpr int kFar = 1 << 20;  // "no brick to sample on this line"

glm::vec2 normalizedRange(glm::vec2 range, glm::vec2 m) {
  const float a = range.x * m.x + m.y, b = range.y * m.x + m.y;
  return {std::min(a, b), std::max(a, b)};
}

// One pass of the separable L-infinity distance along a line of n values:
// out[i] = min_j max(|i - j|, in[j]). n is a brick count (tens), so the
// quadratic form is cheaper than anything clever.
void linePass(std::vector<int>& line, std::vector<int>& scratch) {
  const int n = static_cast<int>(line.size());
  scratch.assign(line.begin(), line.end());
  for (int i = 0; i < n; ++i) {
    int best = kFar;
    for (int j = 0; j < n; ++j) best = std::min(best, std::max(std::abs(i - j), scratch[static_cast<std::size_t>(j)]));
    line[static_cast<std::size_t>(i)] = best;
  }
}

}  // namespace

glm::vec2 normalizedMapping(const Volume& volume) {
  const glm::dvec2 r = volume.dataRange();
  const double width = r.y - r.x;
  if (!(width > 0.0)) return {0.0f, 0.0f};
  return {static_cast<float>(1.0 / width), static_cast<float>(-r.x / width)};
}

std::vector<std::uint8_t> bricksVisibleIn(const BrickRanges& ranges, glm::vec2 toNormalized,
                                          std::span<const std::uint8_t> alphaTable) {
  std::vector<std::uint8_t> out(ranges.count(), 0);
  const int n = static_cast<int>(alphaTable.size());
  if (n == 0) return out;
  // prefix[i] = visible entries before i: a range query is two reads.
  std::vector<int> prefix(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + (alphaTable[static_cast<std::size_t>(i)] > 0 ? 1 : 0);
  auto entry = [&](float v) {
    const float x = std::clamp(v, 0.0f, 1.0f) * static_cast<float>(n - 1);
    return static_cast<int>(std::lround(x));
  };
  for (std::size_t i = 0; i < ranges.count(); ++i) {
    const glm::vec2 r = normalizedRange(ranges.range(i), toNormalized);
    const int a = std::max(0, entry(r.x) - 1), b = std::min(n - 1, entry(r.y) + 1);
    out[i] = prefix[b + 1] - prefix[a] > 0 ? 1 : 0;
  }
  return out;
}

std::vector<std::uint8_t> bricksReaching(const BrickRanges& ranges, glm::vec2 toNormalized, float threshold) {
  std::vector<std::uint8_t> out(ranges.count(), 0);
  // A little below the threshold: the shader compares in the texture's
  // units, a rounding away from here.
  const float t = threshold - 1e-5f;
  for (std::size_t i = 0; i < ranges.count(); ++i)
    out[i] = normalizedRange(ranges.range(i), toNormalized).y >= t ? 1 : 0;
  return out;
}

std::vector<std::uint8_t> bricksAbove(const BrickRanges& ranges, glm::vec2 toNormalized, float level) {
  std::vector<std::uint8_t> out(ranges.count(), 0);
  for (std::size_t i = 0; i < ranges.count(); ++i)
    out[i] = normalizedRange(ranges.range(i), toNormalized).y > level ? 1 : 0;
  return out;
}

std::array<float, 4> mipLevels(const BrickRanges& ranges, glm::vec2 toNormalized) {
  std::vector<float> maxima(ranges.count());
  for (std::size_t i = 0; i < ranges.count(); ++i) maxima[i] = normalizedRange(ranges.range(i), toNormalized).y;
  std::sort(maxima.begin(), maxima.end());
  std::array<float, 4> levels{};
  const double quantiles[4] = {0.25, 0.5, 0.75, 0.9375};
  for (int k = 0; k < 4; ++k) {
    const auto at = static_cast<std::size_t>(quantiles[k] * static_cast<double>(maxima.size() - 1));
    levels[static_cast<std::size_t>(k)] = maxima.empty() ? 0.0f : maxima[at];
  }
  return levels;
}

std::vector<std::uint8_t> chebyshevDistances(glm::ivec3 bricks, std::span<const std::uint8_t> mustSample) {
  const std::size_t count = static_cast<std::size_t>(bricks.x) * bricks.y * bricks.z;
  std::vector<int> d(count);
  for (std::size_t i = 0; i < count; ++i) d[i] = mustSample[i] ? 0 : kFar;
  // The L-infinity distance transform is separable: one pass along each
  // axis, over every line of bricks along it.
  const std::size_t stride[3] = {1, static_cast<std::size_t>(bricks.x),
                                 static_cast<std::size_t>(bricks.x) * static_cast<std::size_t>(bricks.y)};
  std::vector<int> line, scratch;
  for (int axis = 0; axis < 3; ++axis) {
    const int n = bricks[axis], u = bricks[(axis + 1) % 3], v = bricks[(axis + 2) % 3];
    const std::size_t su = stride[(axis + 1) % 3], sv = stride[(axis + 2) % 3], s = stride[axis];
    line.resize(static_cast<std::size_t>(n));
    for (int b = 0; b < v; ++b)
      for (int a = 0; a < u; ++a) {
        const std::size_t base = static_cast<std::size_t>(a) * su + static_cast<std::size_t>(b) * sv;
        for (int k = 0; k < n; ++k) line[static_cast<std::size_t>(k)] = d[base + static_cast<std::size_t>(k) * s];
        linePass(line, scratch);
        for (int k = 0; k < n; ++k) d[base + static_cast<std::size_t>(k) * s] = line[static_cast<std::size_t>(k)];
      }
  }
  std::vector<std::uint8_t> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = static_cast<std::uint8_t>(std::min(d[i], 255));
  return out;
}

}  // namespace voxflow
