#pragma once
// The histogram of a volume's normalised values (what a transfer function
// sees, [0,1] over the data range) and the thresholds read from it: the
// `auto` opacity of the renderers the motion techniques use.
//
// A time series shares one histogram over all of its steps
// (SeriesHistogram, made by VolumeSequence::withSharedDataRange), so the
// threshold is the same at every step: a pixel that changes coverage
// between two steps changed in the data, not in its own step's statistics.
//
// The histogram is owned by the series' steps themselves, not kept in a
// table beside them: withSharedDataRange hands out each step as a
// shared_ptr whose deleter (SeriesStep) holds the step's original owner and
// the series' histogram. Every copy of that pointer (a port's data, a
// selector's output) shares the control block, so a renderer given one step
// finds its series (std::get_deleter), and the histogram lives exactly as
// long as some step of the series does.
#include <array>
#include <memory>
#include <mutex>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow {

class Volume;

struct ValueHistogram {
  static constexpr int kBins = 256;  // bin i holds values in [i/256, (i+1)/256)
  std::array<double, kBins> counts{};
  double total() const;
  void add(const ValueHistogram& other);
};

// Every voxel's normalised value (Volume::normalizedAt), binned.
ValueHistogram histogramOf(const Volume& volume);
// Only the voxels whose centres ((i + 0.5) / dims) lie in the box [lo, hi]
// of model space [0,1]^3: a region of interest.
ValueHistogram histogramOf(const Volume& volume, glm::vec3 lo, glm::vec3 hi);

// Otsu's two-class threshold: the normalised value t (a bin boundary) that
// maximises the between-class variance of {v < t} and {v >= t}. 0.5 for an
// empty or constant histogram.
float otsuThreshold(const ValueHistogram& histogram);
// Otsu's threshold among the values at or above `lower` only: applied to
// otsuThreshold's upper class, it splits the bright class once more (a
// bright-blood MR cine: the first split separates air from the body, this
// one the blood pool from the myocardium).
float otsuThresholdAbove(const ValueHistogram& histogram, float lower);
// The normalised value below which `fraction` (0..1) of the voxels lie.
float percentileThreshold(const ValueHistogram& histogram, float fraction);

// The histogram of all steps of one series, computed the first time anyone
// asks (thread-safe), so that reading a series costs nothing until a
// renderer in `auto` mode needs it. It holds the steps weakly (they hold it).
class SeriesHistogram {
 public:
  const ValueHistogram& get() const;
  // The histogram of the steps' voxels within a box of model space
  // (histogramOf(volume, lo, hi)), computed on each call.
  ValueHistogram within(glm::vec3 lo, glm::vec3 hi) const;

 private:
  friend std::vector<std::shared_ptr<const Volume>> asSeries(std::vector<std::shared_ptr<const Volume>>);
  std::vector<std::weak_ptr<const Volume>> steps_;
  mutable std::once_flag once_;
  mutable ValueHistogram histogram_;
};

// The deleter of a series' step (see above): releasing the last copy of
// the step releases its original owner and its share of the histogram
// (the control block, and so this deleter, outlives that while the
// histogram's weak pointers to the steps remain: holding on would be a cycle).
struct SeriesStep {
  std::shared_ptr<const Volume> owner;
  std::shared_ptr<const SeriesHistogram> series;
  void operator()(const Volume*) {
    owner.reset();
    series.reset();
  }
};

// `steps` as steps of one series: each shares the voxels of its original,
// and all carry one SeriesHistogram of them. A step of an older series (a
// series of files, each read as a series of its own first) is taken from
// its original owner: the new pointers carry only the new histogram.
std::vector<std::shared_ptr<const Volume>> asSeries(std::vector<std::shared_ptr<const Volume>> steps);

// The series `volume` is a step of, or null.
std::shared_ptr<const SeriesHistogram> seriesHistogramOf(const std::shared_ptr<const Volume>& volume);

// The histogram a renderer's `auto` mode uses for `volume`: its series'
// when it has one, else its own.
ValueHistogram autoHistogram(const std::shared_ptr<const Volume>& volume);
// The same within a box of model space (a region of interest).
ValueHistogram autoHistogram(const std::shared_ptr<const Volume>& volume, glm::vec3 lo, glm::vec3 hi);

}  // namespace voxflow
