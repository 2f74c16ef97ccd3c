#include "voxflow/animation/key.h"

namespace voxflow::animation {

std::string_view interpolationName(Interpolation i) {
  switch (i) {
    case Interpolation::Step: return "step";
    case Interpolation::Linear: return "linear";
    case Interpolation::CatmullRom: return "catmull-rom";
  }
  return "linear";
}

std::string_view easingName(Easing e) {
  switch (e) {
    case Easing::None: return "none";
    case Easing::In: return "in";
    case Easing::Out: return "out";
    case Easing::InOut: return "in-out";
  }
  return "none";
}

std::optional<Interpolation> parseInterpolation(std::string_view name) {
  for (auto i : {Interpolation::Step, Interpolation::Linear, Interpolation::CatmullRom})
    if (interpolationName(i) == name) return i;
  return std::nullopt;
}

std::optional<Easing> parseEasing(std::string_view name) {
  for (auto e : {Easing::None, Easing::In, Easing::Out, Easing::InOut})
    if (easingName(e) == name) return e;
  return std::nullopt;
}

}  // namespace voxflow::animation
