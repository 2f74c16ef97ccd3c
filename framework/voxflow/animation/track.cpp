#include "voxflow/animation/track.h"

#include <algorithm>
#include <cmath>

#include "voxflow/animation/camera_interpolation.h"
#include "voxflow/animation/color_interpolation.h"
#include "voxflow/animation/easing.h"
#include "voxflow/animation/interpolation.h"
#include "voxflow/animation/transfer_function_blend.h"
#include "voxflow/properties/color_property.h"

namespace voxflow::animation {
namespace {

using json = nlohmann::json;

std::vector<double> numbers(const json& v) {
  if (v.is_number()) return {v.get<double>()};
  std::vector<double> out;
  for (const auto& x : v) out.push_back(x.get<double>());
  return out;
}

glm::vec4 colorOf(const json& v) {
  if (v.is_string()) return *parseHexColor(v.get<std::string>());
  glm::vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
  for (std::size_t i = 0; i < v.size() && i < 4; ++i) c[static_cast<int>(i)] = v[i].get<float>();
  return c;
}

TransferFunction transferFunctionOf(const json& v) {
  if (v.is_string()) return TransferFunction::preset(v.get<std::string>());
  return v.get<TransferFunction>();
}

}  // namespace

ValueKind valueKindOf(std::string_view type) {
  if (type == "int" || type.starts_with("ivec")) return ValueKind::Integer;
  if (type == "float" || type == "double" || type.starts_with("vec")) return ValueKind::Number;
  if (type == "color") return ValueKind::Color;
  if (type == "camera") return ValueKind::Camera;
  if (type == "transfer_function") return ValueKind::TransferFunction;
  return ValueKind::Discrete;
}

std::string checkValueShape(ValueKind kind, const json& value) {
  try {
    switch (kind) {
      case ValueKind::Discrete: return "";
      case ValueKind::Number:
      case ValueKind::Integer:
        if (value.is_number()) return "";
        if (value.is_array() && !value.empty() &&
            std::all_of(value.begin(), value.end(), [](const json& x) { return x.is_number(); }))
          return "";
        return "expected a number or a list of numbers, got " + value.dump();
      case ValueKind::Color:
        if (value.is_string() && parseHexColor(value.get<std::string>())) return "";
        if (value.is_array() && (value.size() == 3 || value.size() == 4) &&
            std::all_of(value.begin(), value.end(), [](const json& x) { return x.is_number(); }))
          return "";
        return "expected a colour ([r, g, b, a] or \"#rrggbb\"), got " + value.dump();
      case ValueKind::Camera: (void)value.get<Camera>(); return "";
      case ValueKind::TransferFunction:
        if (value.is_string()) {
          const auto names = TransferFunction::presetNames();
          if (std::find(names.begin(), names.end(), value.get<std::string>()) == names.end())
            return "no transfer function preset " + value.dump();
          return "";
        }
        (void)value.get<TransferFunction>();
        return "";
    }
  } catch (const std::exception& e) {
    return std::string("malformed value: ") + e.what();
  }
  return "";
}

void Track::sortKeys() {
  std::stable_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.time < b.time; });
}

json Track::valueAt(double time, ValueKind kind) const {
  if (keys.empty()) return nullptr;
  if (time <= keys.front().time) return keys.front().value;
  if (time >= keys.back().time) return keys.back().value;
  const auto after = std::upper_bound(keys.begin(), keys.end(), time, [](double t, const Key& k) { return t < k.time; });
  const std::size_t i = static_cast<std::size_t>(after - keys.begin()) - 1;
  const Key& k1 = keys[i];
  const Key& k2 = keys[i + 1];
  const Interpolation interpolation = kind == ValueKind::Discrete ? Interpolation::Step : k1.interpolation;
  if (interpolation == Interpolation::Step) return k1.value;
  const double span = k2.time - k1.time;
  const double u = ease(k1.easing, span > 0.0 ? (time - k1.time) / span : 1.0);
  // The keys around the segment; at the ends the end key stands in.
  const std::array<const json*, 4> p{&keys[i == 0 ? 0 : i - 1].value, &k1.value, &k2.value,
                                     &keys[std::min(i + 2, keys.size() - 1)].value};
  const auto w = interpolationWeights(interpolation, u);
  switch (kind) {
    case ValueKind::Number:
    case ValueKind::Integer: {
      const std::array<std::vector<double>, 4> values{numbers(*p[0]), numbers(*p[1]), numbers(*p[2]), numbers(*p[3])};
      auto blended = blendNumbers(values, w);
      // Catmull-Rom overshoots past the keys near a turn; kept within the
      // keys' own span per component, so a value the property accepted at
      // every key (a range, an int's bounds) is accepted between them too.
      for (std::size_t c = 0; c < blended.size(); ++c) {
        double lo = values[1][c], hi = values[1][c];
        for (const auto& v : values)
          if (c < v.size()) lo = std::min(lo, v[c]), hi = std::max(hi, v[c]);
        blended[c] = std::clamp(blended[c], lo, hi);
      }
      json out = json::array();
      for (double x : blended) {
        if (kind == ValueKind::Integer) out.push_back(static_cast<long long>(std::llround(x)));
        else out.push_back(x);
      }
      return k1.value.is_number() ? out[0] : out;
    }
    case ValueKind::Color: {
      const glm::vec4 c = blendColors({colorOf(*p[0]), colorOf(*p[1]), colorOf(*p[2]), colorOf(*p[3])}, w);
      return json::array({c.r, c.g, c.b, c.a});
    }
    case ValueKind::Camera:
      return interpolateCameras({p[0]->get<Camera>(), p[1]->get<Camera>(), p[2]->get<Camera>(), p[3]->get<Camera>()},
                                interpolation, u);
    case ValueKind::TransferFunction: {
      const std::array<TransferFunction, 4> f{transferFunctionOf(*p[0]), transferFunctionOf(*p[1]),
                                              transferFunctionOf(*p[2]), transferFunctionOf(*p[3])};
      return blendTransferFunctions({&f[0], &f[1], &f[2], &f[3]}, w);
    }
    case ValueKind::Discrete: break;
  }
  return k1.value;
}

}  // namespace voxflow::animation
