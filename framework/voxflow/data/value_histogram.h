#pragma once
// The histogram of a volume's normalised values (what a transfer function
// sees, [0,1] over the data range) and the thresholds read from it: the
// `auto` opacity of the renderers the motion techniques use.
//
// A time series shares one histogram over all of its steps
// (SeriesHistogram, attached to every step by VolumeSequence), so the
// threshold is the same at every step: a pixel that changes coverage
// between two steps changed in the data, not in its own step's statistics.
#include <array>
#include <memory>
#include <mutex>
#include <vector>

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
// renderer in `auto` mode needs it.
class SeriesHistogram {
 public:
  explicit SeriesHistogram(std::vector<std::weak_ptr<const Volume>> steps) : steps_(std::move(steps)) {}
  const ValueHistogram& get() const;
  // Whether `volume` is one of its steps.
  bool has(const Volume* volume) const;
  bool expired() const;

 private:
  std::vector<std::weak_ptr<const Volume>> steps_;
  mutable std::once_flag once_;
  mutable ValueHistogram histogram_;
};

// Which series a step belongs to. Readers and phantoms register the steps
// of every sequence they make (VolumeSequence::withSharedDataRange does);
// the membership is kept beside the volumes, not in them, and holds them
// weakly: a series whose steps are all gone is forgotten at the next
// registration.
void registerSeries(const std::vector<std::shared_ptr<const Volume>>& steps);
// The series `volume` is a step of, or null.
std::shared_ptr<const SeriesHistogram> seriesHistogramOf(const Volume& volume);

// The histogram a renderer's `auto` mode uses for `volume`: its series'
// when it has one, else its own.
ValueHistogram autoHistogram(const Volume& volume);

}  // namespace voxflow
