#include "voxflow/animation/network_time_track.h"

#include <cmath>

#include "voxflow/animation/track.h"

namespace voxflow::animation {

int NetworkTimeTrack::stepAt(int frame, const AnimationClock& clock) const {
  int step = firstStep;
  if (framesPerStep > 0) {
    step = firstStep + frame / framesPerStep;
  } else {
    Track track{"time", keys};
    const auto value = track.valueAt(clock.timeOfFrame(frame), ValueKind::Number);
    if (value.is_number()) step = static_cast<int>(std::lround(value.get<double>()));
  }
  if (steps && *steps > 0) {
    const int offset = ((step - firstStep) % *steps + *steps) % *steps;
    step = firstStep + offset;
  }
  return step;
}

}  // namespace voxflow::animation
