#include "volume/auto_opacity.h"

#include <algorithm>

#include "voxflow/data/value_histogram.h"

namespace voxflow {

TransferFunction withStepOpacity(const TransferFunction& tf, float threshold) {
  threshold = std::clamp(threshold, 0.0f, 1.0f);
  // The original keys keep their colours (colour is interpolated between
  // keys, so keys at the same places keep it exact); two keys at the
  // threshold make the step: just below it transparent, at it opaque.
  constexpr float kStep = 1e-4f;
  std::vector<TransferKey> keys;
  for (const auto& k : tf.keys())
    if (std::abs(k.position - threshold) > kStep)
      keys.push_back({k.position, glm::vec4(glm::vec3(k.color), k.position >= threshold ? 1.0f : 0.0f)});
  const glm::vec3 at = glm::vec3(tf.evaluate(threshold));
  if (threshold > 0.0f) keys.push_back({std::max(0.0f, threshold - kStep), glm::vec4(at, 0.0f)});
  keys.push_back({threshold, glm::vec4(at, 1.0f)});
  if (tf.keys().empty()) keys.push_back({1.0f, glm::vec4(glm::vec3(tf.evaluate(1.0f)), 1.0f)});
  return TransferFunction(std::move(keys));
}

AutoOpacity::AutoOpacity()
    : mode_("opacity", "Opacity",
            {{"transfer_function", "From the transfer function"},
             {"auto", "Automatic (Otsu threshold of the series)"},
             {"auto_bright", "Automatic, brightest class (Otsu within Otsu's upper class)"},
             {"percentile", "Automatic (percentile of the series)"}},
            "transfer_function"),
      percentile_("opacity_percentile", "Transparent share (percentile mode)", 0.9f, 0.0f, 1.0f),
      roiMin_("opacity_roi_min", "Threshold region from", glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(1.0f)),
      roiMax_("opacity_roi_max", "Threshold region to", glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(1.0f)) {
  mode_.document(
      "transfer_function: the function's own opacity; auto: opaque from Otsu's two-class threshold of the whole "
      "series' histogram on, transparent below, colours still from the transfer function; auto_bright: the same split "
      "once more within the upper class (the blood pool of a bright-blood MR cine); percentile: the threshold below "
      "which opacity_percentile of the voxels lie. Every time step shares the threshold; in a RayCaster's iso mode it "
      "is also the iso value.");
  percentile_.document("In percentile mode, the share of the series' voxels that stays transparent.",
                       "fraction of the voxels (0..1)");
  roiMin_.document(
      "The region of interest whose voxels (of every step) make the automatic threshold's histogram: a box in the "
      "volume's [0,1]^3 from this corner (draw it with Ctrl + left drag on a slice's canvas).",
      "fraction of the volume's extent (0..1)");
  roiMax_.document("The region of interest's opposite corner (default: the whole volume).",
                   "fraction of the volume's extent (0..1)");
  const auto automatic = mode_.isOneOf({"auto", "auto_bright", "percentile"});
  percentile_.showWhen(mode_.isOneOf({"percentile"}));
  roiMin_.showWhen(automatic);
  roiMax_.showWhen(automatic);
}

float AutoOpacity::threshold(const std::shared_ptr<const Volume>& volume) {
  const auto series = seriesHistogramOf(volume);
  const glm::vec3 lo = roiLow(), hi = roiHigh();
  const bool same = cachedMode_ == mode_.get() && cachedPercentile_ == percentile_.get() && cachedLow_ == lo &&
                    cachedHigh_ == hi && (series ? series_.lock() == series : volume_.lock() == volume);
  if (same && threshold_ >= 0.0f) return threshold_;
  const ValueHistogram h = hasRoi() ? autoHistogram(volume, lo, hi) : autoHistogram(volume);
  threshold_ = mode_.is("percentile")    ? percentileThreshold(h, percentile_.get())
               : mode_.is("auto_bright") ? otsuThresholdAbove(h, otsuThreshold(h))
                                         : otsuThreshold(h);
  volume_ = volume;
  series_ = series;
  cachedMode_ = mode_.get();
  cachedPercentile_ = percentile_.get();
  cachedLow_ = lo;
  cachedHigh_ = hi;
  return threshold_;
}

void AutoOpacity::setRoi(glm::vec3 lo, glm::vec3 hi) {
  roiMin_.set(glm::clamp(glm::min(lo, hi), 0.0f, 1.0f));
  roiMax_.set(glm::clamp(glm::max(lo, hi), 0.0f, 1.0f));
}

void AutoOpacity::mark(TransferFunctionProperty& tf) const {
  if (!isAuto() || threshold_ < 0.0f) {
    tf.clearMark();
    return;
  }
  std::string what = mode_.is("percentile")    ? "threshold (percentile"
                     : mode_.is("auto_bright") ? "threshold (Otsu, bright"
                                               : "threshold (Otsu";
  tf.setMark(threshold_, what + (hasRoi() ? ", region)" : ")"));
}

TransferFunction AutoOpacity::apply(const TransferFunction& tf, const std::shared_ptr<const Volume>& volume) {
  if (!isAuto() || !volume) return tf;
  return withStepOpacity(tf, threshold(volume));
}

}  // namespace voxflow
