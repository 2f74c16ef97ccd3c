#pragma once
// Interaction coarseness (Voreen's name for it): while the mouse drags in a
// canvas and the evaluations it causes are slow (a ray caster re-renders),
// every canvas asks its inputs for an image coarseness times smaller on each
// side, so the drag stays fluid; when the button is released everything
// renders at full size again, and the picture equals `voxflow render`'s.
//
// The factor adapts: a drag starts at full size; after each evaluation the
// drag caused, the full-size cost is estimated (time x factor^2) and the
// factor becomes the smallest one whose frame fits kTargetMs. Cheap drags
// (a cross-hair move, 5 ms) therefore never coarsen, and a coarsened ray
// caster is never re-run only because the factor changed back and forth:
// within one drag the factor only grows.
#include <algorithm>
#include <cmath>

namespace voxflow::editor {

class InteractionCoarseness {
 public:
  // The evaluation time a drag frame should fit in (about 12 frames per
  // second with the UI's own frame).
  static constexpr double kTargetMs = 60.0;
  static constexpr int kMaxFactor = 8;

  // Called once per frame before evaluating: whether a canvas drag is in
  // progress. Returns the factor to render with.
  int beforeEvaluation(bool dragging) {
    if (!dragging) factor_ = 1;
    dragging_ = dragging;
    return factor_;
  }
  // Called after evaluating, with its time, when it ran anything.
  void afterEvaluation(double ms) {
    if (!dragging_) return;
    const double fullMs = ms * factor_ * factor_;
    const int wanted = static_cast<int>(std::ceil(std::sqrt(fullMs / kTargetMs)));
    factor_ = std::clamp(std::max(factor_, wanted), 1, kMaxFactor);
  }
  int factor() const { return factor_; }

 private:
  int factor_ = 1;
  bool dragging_ = false;
};

}  // namespace voxflow::editor
