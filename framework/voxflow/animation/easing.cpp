#include "voxflow/animation/easing.h"

#include <algorithm>

namespace voxflow::animation {

double ease(Easing easing, double u) {
  u = std::clamp(u, 0.0, 1.0);
  switch (easing) {
    case Easing::None: return u;
    case Easing::In: return u * u * u;  // cubic: zero speed at the start
    case Easing::Out: {
      const double v = 1.0 - u;
      return 1.0 - v * v * v;
    }
    case Easing::InOut: return u * u * (3.0 - 2.0 * u);  // smoothstep: zero speed at both ends
  }
  return u;
}

}  // namespace voxflow::animation
