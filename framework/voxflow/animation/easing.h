#pragma once
// Easing curves on a segment's time fraction u in [0,1]: each maps 0 to 0
// and 1 to 1 and is monotone, so keys are still hit exactly and the value
// never runs backwards between them.
#include "voxflow/animation/key.h"

namespace voxflow::animation {

double ease(Easing easing, double u);

}  // namespace voxflow::animation
