#pragma once
// Transfer functions blend on a common table: every function is resampled
// at the union of all their key positions (exact, since each is piecewise
// linear between its keys), and the samples are blended position by
// position. So two functions with different key counts still blend, and
// the blend at weight 1 is the function itself.
#include <array>

#include "voxflow/properties/transfer_function.h"

namespace voxflow::animation {

// The common table: every key position of the functions, sorted, without
// duplicates (positions closer than 1e-6 are one).
std::vector<float> commonPositions(const std::array<const TransferFunction*, 4>& functions);

// Blends with `weights` (colours and opacities clamped to [0,1]).
TransferFunction blendTransferFunctions(const std::array<const TransferFunction*, 4>& functions,
                                        const std::array<double, 4>& weights);

}  // namespace voxflow::animation
