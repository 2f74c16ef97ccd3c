#pragma once
// The renderers' automatic opacity (SliceRenderer, RayCaster): instead of
// the transfer function's alpha, everything at or above a threshold read
// from the data's histogram is opaque and everything below transparent;
// the colours stay the transfer function's. A physician need not tune an
// opacity ramp per scanner: Otsu's two-class threshold separates the bright
// class (an MR cine's blood pool, a CT's bone and contrast) from the rest.
// The histogram is the series' (value_histogram.h), so every step of a
// time series shares the threshold and coverage differences are real.
//
// Properties (declared here once, added by each renderer):
//   opacity             transfer_function (default: today's behaviour) |
//                       auto (Otsu) | auto_bright (Otsu within Otsu's upper
//                       class: the brightest class, e.g. the blood pool of a
//                       bright-blood MR cine, where plain Otsu only splits
//                       air from the body) | percentile
//   opacity_percentile  0..1 (default 0.9): in percentile mode, the share
//                       of voxels that stays transparent
//   opacity_roi_min, opacity_roi_max
//                       vec3 in the volume's model space [0,1]^3 (default
//                       the whole volume): the region of interest whose
//                       voxels (of every step) make the histogram; drawn on
//                       a SliceRenderer's canvas with Ctrl + left drag
#include <memory>
#include <vector>

#include "voxflow/data/value_histogram.h"
#include "voxflow/data/volume.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/properties/transfer_function.h"
#include "voxflow/properties/transfer_function_property.h"

namespace voxflow {

// `tf`'s colours with alpha 0 below `threshold` and 1 from it on.
TransferFunction withStepOpacity(const TransferFunction& tf, float threshold);

class AutoOpacity {
 public:
  AutoOpacity();
  std::vector<Property*> properties() { return {&mode_, &percentile_, &roiMin_, &roiMax_}; }
  // The region of interest as a box in model space (lo <= hi per axis).
  glm::vec3 roiLow() const { return glm::min(roiMin_.get(), roiMax_.get()); }
  glm::vec3 roiHigh() const { return glm::max(roiMin_.get(), roiMax_.get()); }
  bool hasRoi() const { return roiLow() != glm::vec3(0.0f) || roiHigh() != glm::vec3(1.0f); }
  void setRoi(glm::vec3 lo, glm::vec3 hi);

  bool isAuto() const { return !mode_.is("transfer_function"); }
  // The normalised threshold for `volume` (its series' histogram), cached
  // per volume and setting; call only when isAuto().
  float threshold(const std::shared_ptr<const Volume>& volume);
  // The transfer function to render `volume` with: `tf` itself, or its
  // colours with the automatic step opacity.
  TransferFunction apply(const TransferFunction& tf, const std::shared_ptr<const Volume>& volume);
  // The threshold last used (-1 before any automatic one).
  float lastThreshold() const { return threshold_; }
  // Marks the threshold on `tf`'s histogram in the editor while the mode is
  // automatic (TransferFunctionProperty::setMark), clears the mark when not.
  void mark(TransferFunctionProperty& tf) const;

 private:
  OptionProperty mode_;
  FloatProperty percentile_;
  Vec3Property roiMin_, roiMax_;
  // What threshold_ was computed for.
  std::weak_ptr<const Volume> volume_;
  std::weak_ptr<const SeriesHistogram> series_;
  std::string cachedMode_;
  float cachedPercentile_ = -1.0f;
  glm::vec3 cachedLow_{-1.0f}, cachedHigh_{-1.0f};
  float threshold_ = -1.0f;
};

}  // namespace voxflow
