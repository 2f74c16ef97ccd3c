#include "histogram.h"

#include <algorithm>
#include <cmath>

namespace voxflow::editor {

std::vector<float> computeHistogram(const Volume& volume, int bins) {
  std::vector<float> counts(bins, 0.0f);
  const glm::ivec3 d = volume.dimensions();
  const double total = static_cast<double>(d.x) * d.y * d.z;
  const int stride = std::max(1, static_cast<int>(std::ceil(std::cbrt(total / 2.0e6))));
  for (int z = 0; z < d.z; z += stride)
    for (int y = 0; y < d.y; y += stride)
      for (int x = 0; x < d.x; x += stride) {
        const float v = volume.normalizedAt(x, y, z);
        counts[std::clamp(static_cast<int>(v * bins), 0, bins - 1)] += 1.0f;
      }
  return counts;
}

const std::vector<float>& HistogramCache::get(const std::shared_ptr<const Volume>& volume, int bins) {
  if (!volume) {
    counts_.clear();
    volume_.reset();
    address_ = nullptr;
    return counts_;
  }
  if (volume.get() != address_ || volume_.expired() || static_cast<int>(counts_.size()) != bins) {
    counts_ = computeHistogram(*volume, bins);
    volume_ = volume;
    address_ = volume.get();
  }
  return counts_;
}

}  // namespace voxflow::editor
