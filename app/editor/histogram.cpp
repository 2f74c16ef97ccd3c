#include "histogram.h"

#include <algorithm>
#include <cmath>

namespace voxflow::editor {

std::vector<float> computeHistogram(const Volume& volume, int bins, int channel) {
  std::vector<float> counts(bins, 0.0f);
  if (channel < 0 || channel >= volume.channels()) return {};
  // One channel of several: its own range, as the multi-channel renderer maps it.
  const glm::dvec2 range = volume.channels() > 1 ? volume.channelRange(channel) : volume.dataRange();
  const double span = range.y > range.x ? range.y - range.x : 1.0;
  const glm::ivec3 d = volume.dimensions();
  const double total = static_cast<double>(d.x) * d.y * d.z;
  const int stride = std::max(1, static_cast<int>(std::ceil(std::cbrt(total / 2.0e6))));
  for (int z = 0; z < d.z; z += stride)
    for (int y = 0; y < d.y; y += stride)
      for (int x = 0; x < d.x; x += stride) {
        const float v = static_cast<float>((volume.valueAt(x, y, z, channel) - range.x) / span);
        counts[std::clamp(static_cast<int>(v * bins), 0, bins - 1)] += 1.0f;
      }
  return counts;
}

const std::vector<float>& HistogramCache::get(const std::shared_ptr<const Volume>& volume, int channel, int bins) {
  if (!volume || channel < 0 || channel >= volume->channels()) return none_;
  if (volume.get() != address_ || volume_.expired() || bins != bins_) {
    counts_.assign(static_cast<std::size_t>(volume->channels()), {});
    volume_ = volume;
    address_ = volume.get();
    bins_ = bins;
  }
  auto& counts = counts_[static_cast<std::size_t>(channel)];
  if (counts.empty()) counts = computeHistogram(*volume, bins, channel);
  return counts;
}

}  // namespace voxflow::editor
