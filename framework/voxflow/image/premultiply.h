#pragma once
// Straight to premultiplied alpha, the one place it is written.
//
// Images hold premultiplied colour (voxflow/data/image.h); colour properties,
// transfer functions and PNG files hold straight colour. Everything that
// turns one into the other calls this, so "which convention is this value
// in" has one answer to look up.
#include <glm/glm.hpp>

namespace voxflow {

// (rgb * a, a) from straight (rgb, a).
inline glm::vec4 premultiply(glm::vec4 straight) { return {glm::vec3(straight) * straight.a, straight.a}; }

// A straight colour drawn at opacity `alpha` (its own alpha ignored),
// premultiplied: (rgb * alpha, alpha).
inline glm::vec4 premultiply(glm::vec3 straight, float alpha) { return premultiply(glm::vec4(straight, alpha)); }

}  // namespace voxflow
