#include "voxflow/animation/interpolation.h"

namespace voxflow::animation {

std::array<double, 4> interpolationWeights(Interpolation interpolation, double u) {
  switch (interpolation) {
    case Interpolation::Step: return {0.0, 1.0, 0.0, 0.0};
    case Interpolation::Linear: return {0.0, 1.0 - u, u, 0.0};
    case Interpolation::CatmullRom: {
      // Uniform Catmull-Rom (tension 1/2): passes through p1 at u=0 and p2 at u=1.
      const double u2 = u * u, u3 = u2 * u;
      return {0.5 * (-u3 + 2.0 * u2 - u), 0.5 * (3.0 * u3 - 5.0 * u2 + 2.0), 0.5 * (-3.0 * u3 + 4.0 * u2 + u),
              0.5 * (u3 - u2)};
    }
  }
  return {0.0, 1.0, 0.0, 0.0};
}

std::vector<double> blendNumbers(const std::array<std::vector<double>, 4>& values, const std::array<double, 4>& weights) {
  std::vector<double> out(values[1].size(), 0.0);
  for (std::size_t k = 0; k < 4; ++k) {
    if (weights[k] == 0.0) continue;
    for (std::size_t i = 0; i < out.size() && i < values[k].size(); ++i) out[i] += weights[k] * values[k][i];
  }
  return out;
}

}  // namespace voxflow::animation
