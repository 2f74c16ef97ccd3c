#pragma once
// Interpolation as weights: a segment between keys p1 and p2 at fraction u
// is sum(w_i * p_i) over the keys p0..p3 around it. Step gives (0,1,0,0),
// linear (0,1-u,u,0), Catmull-Rom its cubic basis (the weights sum to 1, so
// a constant stays constant and equally spaced values move uniformly). Every
// kind of value that can be summed (numbers, linear-RGB colours, resampled
// transfer functions) blends with the same weights; cameras have their own
// rule (camera_interpolation.h).
#include <array>
#include <vector>

#include "voxflow/animation/key.h"

namespace voxflow::animation {

std::array<double, 4> interpolationWeights(Interpolation interpolation, double u);

// Weighted sum of equally long vectors of numbers.
std::vector<double> blendNumbers(const std::array<std::vector<double>, 4>& values, const std::array<double, 4>& weights);

}  // namespace voxflow::animation
