#include "voxflow/animation/animation_clock.h"

#include <cmath>

namespace voxflow::animation {

int AnimationClock::frameCount() const {
  // The epsilon keeps 2 s at 29.97 fps from losing a frame to rounding of the product.
  return static_cast<int>(std::floor(duration * fps + 0.5 + 1e-9));
}

}  // namespace voxflow::animation
