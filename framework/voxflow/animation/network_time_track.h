#pragma once
// The network's time (the int properties its "time" names, Network::setTime)
// as a track: either one time step every `framesPerStep` frames from
// `firstStep` (wrapping after `steps` steps when given, for a beating heart
// that loops), or keys whose values are time steps, interpolated like any
// number and snapped to the nearest whole step.
#include <optional>
#include <vector>

#include "voxflow/animation/animation_clock.h"
#include "voxflow/animation/key.h"

namespace voxflow::animation {

struct NetworkTimeTrack {
  int framesPerStep = 0;  // > 0: steps by frame count; 0: by keys
  int firstStep = 0;
  std::optional<int> steps;  // wrap after this many steps
  std::vector<Key> keys;

  // The time step of `frame`.
  int stepAt(int frame, const AnimationClock& clock) const;
  bool operator==(const NetworkTimeTrack&) const = default;
};

}  // namespace voxflow::animation
