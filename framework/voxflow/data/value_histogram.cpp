#include "voxflow/data/value_histogram.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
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

// Bins the voxels of index range [first, last) per axis (x fastest).
template <typename T>
void binBox(const Volume& v, glm::ivec3 first, glm::ivec3 last, ValueHistogram& h) {
  const glm::dvec2 range = v.dataRange();
  const double width = range.y - range.x;
  const auto bytes = v.bytes();
  const glm::ivec3 d = v.dimensions();
  for (int z = first.z; z < last.z; ++z)
    for (int y = first.y; y < last.y; ++y) {
      const std::size_t row = (static_cast<std::size_t>(z) * d.y + y) * d.x;
      for (int xi = first.x; xi < last.x; ++xi) {
        T x;
        std::memcpy(&x, bytes.data() + (row + xi) * sizeof(T), sizeof(T));  // no alignment guarantee
        if constexpr (std::is_floating_point_v<T>)
          if (!std::isfinite(x)) continue;
        // As normalizedAt: a constant volume maps to 0.
        const double t = width > 0.0 ? std::clamp((static_cast<double>(x) - range.x) / width, 0.0, 1.0) : 0.0;
        h.counts[std::min(ValueHistogram::kBins - 1, static_cast<int>(t * ValueHistogram::kBins))] += 1.0;
      }
    }
}

ValueHistogram histogramOfIndices(const Volume& v, glm::ivec3 first, glm::ivec3 last) {
  if (v.channels() != 1) throw std::invalid_argument("a histogram of values needs a one-channel volume");
  ValueHistogram h;
  switch (v.voxelType()) {
    case VoxelType::UInt8: binBox<std::uint8_t>(v, first, last, h); break;
    case VoxelType::Int16: binBox<std::int16_t>(v, first, last, h); break;
    case VoxelType::UInt16: binBox<std::uint16_t>(v, first, last, h); break;
    case VoxelType::Float32: binBox<float>(v, first, last, h); break;
    case VoxelType::UInt32: binBox<std::uint32_t>(v, first, last, h); break;
  }
  return h;
}

}  // namespace

ValueHistogram histogramOf(const Volume& v) { return histogramOfIndices(v, glm::ivec3(0), v.dimensions()); }

ValueHistogram histogramOf(const Volume& v, glm::vec3 lo, glm::vec3 hi) {
  // Voxel i's centre (i + 0.5) / n lies in [lo, hi] for i in
  // [ceil(lo n - 0.5), floor(hi n - 0.5)].
  const glm::vec3 n(v.dimensions());
  const glm::ivec3 first = glm::max(glm::ivec3(glm::ceil(glm::clamp(lo, 0.0f, 1.0f) * n - 0.5f)), glm::ivec3(0));
  const glm::ivec3 last =
      glm::min(glm::ivec3(glm::floor(glm::clamp(hi, 0.0f, 1.0f) * n - 0.5f)) + 1, v.dimensions());
  if (glm::any(glm::greaterThanEqual(first, last))) return {};
  return histogramOfIndices(v, first, last);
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

ValueHistogram SeriesHistogram::within(glm::vec3 lo, glm::vec3 hi) const {
  ValueHistogram h;
  for (const auto& w : steps_)
    if (auto step = w.lock()) h.add(histogramOf(*step, lo, hi));
  return h;
}

std::vector<std::shared_ptr<const Volume>> asSeries(std::vector<std::shared_ptr<const Volume>> steps) {
  // Unwrap steps of an older series: a step's owner is its voxels' owner,
  // never a chain of series.
  for (auto& step : steps)
    if (step)
      if (const auto* older = std::get_deleter<SeriesStep>(step)) step = older->owner;
  auto series = std::make_shared<SeriesHistogram>();
  std::vector<std::shared_ptr<const Volume>> out;
  out.reserve(steps.size());
  for (auto& step : steps) {
    if (!step) {
      out.push_back(nullptr);
      continue;
    }
    const Volume* raw = step.get();
    out.push_back(std::shared_ptr<const Volume>(raw, SeriesStep{std::move(step), series}));
  }
  // The histogram's steps are the wrapped ones (no one has asked yet).
  series->steps_.assign(out.begin(), out.end());
  return out;
}

std::shared_ptr<const SeriesHistogram> seriesHistogramOf(const std::shared_ptr<const Volume>& volume) {
  if (!volume) return nullptr;
  const auto* step = std::get_deleter<SeriesStep>(volume);
  return step ? step->series : nullptr;
}

ValueHistogram autoHistogram(const std::shared_ptr<const Volume>& volume) {
  if (const auto series = seriesHistogramOf(volume)) return series->get();
  return histogramOf(*volume);
}

ValueHistogram autoHistogram(const std::shared_ptr<const Volume>& volume, glm::vec3 lo, glm::vec3 hi) {
  if (const auto series = seriesHistogramOf(volume)) return series->within(lo, hi);
  return histogramOf(*volume, lo, hi);
}

}  // namespace voxflow
