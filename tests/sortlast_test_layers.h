#pragma once
// Layers for testing sort-last compositing, shared by the single-process
// tests (tests/unit/test_sortlast.cpp) and the MPI check
// (processors/distributed/tests/sortlast_mpi_check.cpp), so both composite
// the same kind of pictures: each rank paints a random rectangle of random
// premultiplied colours and keys, and every `emptyEvery`-th rank paints
// nothing (ranks without data still take part).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "voxflow/sortlast/composite_schedule.h"

namespace voxflow::sortlast::test {

inline std::vector<Layer> randomLayers(int n, glm::ivec2 size, CompositeOp op, std::mt19937& random,
                                       int emptyEvery = 4) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<Layer> layers;
  for (int r = 0; r < n; ++r) {
    Layer l(size, op);
    if (r % emptyEvery != emptyEvery - 1) {
      const glm::ivec2 a(random() % size.x, random() % size.y), b(random() % size.x, random() % size.y);
      for (int y = std::min(a.y, b.y); y <= std::max(a.y, b.y); ++y)
        for (int x = std::min(a.x, b.x); x <= std::max(a.x, b.x); ++x) {
          const float alpha = 0.2f + 0.7f * u(random);
          l.color[l.at(x, y)] = glm::vec4(u(random) * alpha, u(random) * alpha, u(random) * alpha, alpha);
          l.key[l.at(x, y)] = u(random);
        }
    }
    layers.push_back(std::move(l));
  }
  return layers;
}

// The largest difference of any colour component or key (keys compared
// where either is finite: an empty pixel's key is infinite).
inline float largestDifference(const Layer& a, const Layer& b) {
  float d = 0.0f;
  for (std::size_t i = 0; i < a.color.size(); ++i) {
    const glm::vec4 e = glm::abs(a.color[i] - b.color[i]);
    d = std::max({d, e.r, e.g, e.b, e.a});
    if (std::isfinite(a.key[i]) || std::isfinite(b.key[i])) d = std::max(d, std::abs(a.key[i] - b.key[i]));
  }
  return d;
}

}  // namespace voxflow::sortlast::test
