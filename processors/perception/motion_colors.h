#pragma once
// How the motion techniques parameterise a time offset (paper §3: "The
// parameterization is based on the difference in time between the current
// and the preceding/succeeding volumes"), shared by MotionEdges, the
// MotionLegend and the atomic figure workspaces so that all agree:
//
//  - colour: offset -k (k = 1..N) takes the cold ramp at (k-1)/(N-1)
//    (0 when N = 1), offset +k the warm ramp at (k-1)/(M-1). A ramp is a
//    TransferFunction used as a colour ramp (edited with the same editor):
//    position 0 is the nearest step, 1 the farthest; its alpha is the edge's.
//  - thickness: base * falloff^(k-1) for preceding steps, so older steps are
//    thinner; for succeeding steps too when `falloffSucceeding`.
#include <cmath>

#include "voxflow/properties/transfer_function.h"

namespace voxflow::motion {

inline TransferFunction defaultColdRamp() {
  // t-1 light cyan .. t-N deep blue
  return TransferFunction({{0.0f, {0.35f, 0.9f, 1.0f, 1.0f}}, {1.0f, {0.15f, 0.25f, 1.0f, 1.0f}}});
}
inline TransferFunction defaultWarmRamp() {
  // t+1 yellow .. t+M red
  return TransferFunction({{0.0f, {1.0f, 0.95f, 0.2f, 1.0f}}, {1.0f, {1.0f, 0.2f, 0.1f, 1.0f}}});
}

// Ramp position of step k (1-based) of `count`.
inline float rampPosition(int k, int count) { return count > 1 ? float(k - 1) / float(count - 1) : 0.0f; }

// Straight RGBA of the edge of offset `offset` (non-zero).
inline glm::vec4 offsetColor(int offset, int preceding, int succeeding, const TransferFunction& cold,
                             const TransferFunction& warm) {
  return offset < 0 ? cold.evaluate(rampPosition(-offset, preceding)) : warm.evaluate(rampPosition(offset, succeeding));
}

inline float offsetThickness(int offset, float base, float falloff, bool falloffSucceeding) {
  const int k = offset < 0 ? -offset : offset;
  if (offset > 0 && !falloffSucceeding) return base;
  return std::max(1.0f, base * std::pow(falloff, float(k - 1)));
}

// "t−3", "t", "t+2" (with a real minus sign, U+2212).
inline std::string offsetLabel(int offset) {
  if (offset == 0) return "t";
  return offset < 0 ? "t\xE2\x88\x92" + std::to_string(-offset) : "t+" + std::to_string(offset);
}

}  // namespace voxflow::motion
