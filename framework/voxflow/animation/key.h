#pragma once
// A key of an animation track: at `time` (seconds) the target property has
// `value` (the property's own JSON form). `interpolation` and `easing` say
// how the segment that starts at this key runs to the next key.
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace voxflow::animation {

enum class Interpolation { Step, Linear, CatmullRom };
// Easing reshapes a segment's time fraction before interpolation: slow at
// the start (In), at the end (Out) or both (InOut).
enum class Easing { None, In, Out, InOut };

struct Key {
  double time = 0.0;
  nlohmann::json value;
  Interpolation interpolation = Interpolation::Linear;
  Easing easing = Easing::None;
  bool operator==(const Key&) const = default;
};

// "step", "linear", "catmull-rom"; "none", "in", "out", "in-out".
std::string_view interpolationName(Interpolation i);
std::string_view easingName(Easing e);
std::optional<Interpolation> parseInterpolation(std::string_view name);
std::optional<Easing> parseEasing(std::string_view name);

}  // namespace voxflow::animation
