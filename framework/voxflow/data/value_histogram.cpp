#include "voxflow/data/value_histogram.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "voxflow/data/volume.h"

namespace voxflow {

double ValueHistogram::total() const {
  double n = 0.0;
  for (double c : counts) n += c;
  return n;
}

void ValueHistogram::add(const ValueHistogram& other) {
  for (int i = 0; i < kBins; ++i) counts[i] += other.counts[i];
}

namespace {

template <typename T>
void binAll(const Volume& v, ValueHistogram& h) {
  const glm::dvec2 range = v.dataRange();
  const double width = range.y - range.x;
  const auto bytes = v.bytes();
  const std::size_t n = bytes.size() / sizeof(T);
  for (std::size_t i = 0; i < n; ++i) {
    T x;
    std::memcpy(&x, bytes.data() + i * sizeof(T), sizeof(T));  // no alignment guarantee
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(x)) continue;
    // As normalizedAt: a constant volume maps to 0.
    const double t = width > 0.0 ? std::clamp((static_cast<double>(x) - range.x) / width, 0.0, 1.0) : 0.0;
    h.counts[std::min(ValueHistogram::kBins - 1, static_cast<int>(t * ValueHistogram::kBins))] += 1.0;
  }
}

}  // namespace

ValueHistogram histogramOf(const Volume& v) {
  ValueHistogram h;
  switch (v.voxelType()) {
    case VoxelType::UInt8: binAll<std::uint8_t>(v, h); break;
    case VoxelType::Int16: binAll<std::int16_t>(v, h); break;
    case VoxelType::UInt16: binAll<std::uint16_t>(v, h); break;
    case VoxelType::Float32: binAll<float>(v, h); break;
  }
  return h;
}

float otsuThreshold(const ValueHistogram& h) { return otsuThresholdAbove(h, 0.0f); }

float otsuThresholdAbove(const ValueHistogram& h, float lower) {
  const int first =
      std::clamp(static_cast<int>(std::lround(lower * ValueHistogram::kBins)), 0, ValueHistogram::kBins - 1);
  double n = 0.0, sumAll = 0.0;
  for (int i = first; i < ValueHistogram::kBins; ++i) {
    n += h.counts[i];
    sumAll += (i + 0.5) * h.counts[i];
  }
  if (n <= 0.0) return 0.5f;
  double below = 0.0, sumBelow = 0.0, best = -1.0;
  int bestSplit = -1;  // the first bin of the upper class
  for (int split = first + 1; split < ValueHistogram::kBins; ++split) {
    below += h.counts[split - 1];
    sumBelow += (split - 0.5) * h.counts[split - 1];
    const double above = n - below;
    if (below <= 0.0 || above <= 0.0) continue;
    const double meanBelow = sumBelow / below, meanAbove = (sumAll - sumBelow) / above;
    const double between = below * above * (meanBelow - meanAbove) * (meanBelow - meanAbove);
    // Equal variances over a run of empty bins: the middle of the gap.
    if (between > best * (1.0 + 1e-12)) {
      best = between;
      bestSplit = split;
    }
  }
  if (bestSplit < 0) return 0.5f;
  // Extend over the empty bins that follow (same variance) and take the middle.
  int last = bestSplit;
  while (last + 1 < ValueHistogram::kBins && h.counts[last] == 0.0) ++last;
  return static_cast<float>((bestSplit + last) * 0.5 / ValueHistogram::kBins);
}

float percentileThreshold(const ValueHistogram& h, float fraction) {
  const double n = h.total();
  if (n <= 0.0) return 0.5f;
  const double want = std::clamp(static_cast<double>(fraction), 0.0, 1.0) * n;
  double seen = 0.0;
  for (int i = 0; i < ValueHistogram::kBins; ++i) {
    if (seen + h.counts[i] >= want && h.counts[i] > 0.0) {
      const double inside = (want - seen) / h.counts[i];  // linear within the bin
      return static_cast<float>((i + inside) / ValueHistogram::kBins);
    }
    seen += h.counts[i];
  }
  return 1.0f;
}

const ValueHistogram& SeriesHistogram::get() const {
  std::call_once(once_, [this] {
    for (const auto& w : steps_)
      if (auto step = w.lock()) histogram_.add(histogramOf(*step));
  });
  return histogram_;
}

bool SeriesHistogram::has(const Volume* volume) const {
  for (const auto& w : steps_)
    if (auto step = w.lock(); step.get() == volume) return true;
  return false;
}

bool SeriesHistogram::expired() const {
  for (const auto& w : steps_)
    if (!w.expired()) return false;
  return true;
}

namespace {

struct SeriesRegistry {
  std::mutex mutex;
  std::vector<std::shared_ptr<const SeriesHistogram>> series;
};
SeriesRegistry& seriesRegistry() {
  static SeriesRegistry registry;
  return registry;
}

}  // namespace

void registerSeries(const std::vector<std::shared_ptr<const Volume>>& steps) {
  auto histogram =
      std::make_shared<const SeriesHistogram>(std::vector<std::weak_ptr<const Volume>>(steps.begin(), steps.end()));
  auto& r = seriesRegistry();
  std::lock_guard lock(r.mutex);
  // Forget series whose steps are all gone, and those of a step registered
  // again (a series of files, each read as a series of its own first): a
  // step belongs to the newest series only.
  std::erase_if(r.series, [&](const auto& h) {
    if (h->expired()) return true;
    for (const auto& s : steps)
      if (s && h->has(s.get())) return true;
    return false;
  });
  r.series.push_back(std::move(histogram));
}

std::shared_ptr<const SeriesHistogram> seriesHistogramOf(const Volume& volume) {
  auto& r = seriesRegistry();
  std::lock_guard lock(r.mutex);
  for (auto it = r.series.rbegin(); it != r.series.rend(); ++it)
    if ((*it)->has(&volume)) return *it;
  return nullptr;
}

ValueHistogram autoHistogram(const Volume& volume) {
  if (const auto series = seriesHistogramOf(volume)) return series->get();
  return histogramOf(volume);
}

}  // namespace voxflow
