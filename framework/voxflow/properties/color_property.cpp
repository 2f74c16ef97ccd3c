#include "voxflow/properties/color_property.h"

#include <cmath>
#include <cstdlib>

#include "voxflow/properties/json_number.h"
#include "voxflow/properties/property_visitor.h"

namespace voxflow {

std::optional<glm::vec4> parseHexColor(std::string_view text) {
  if (text.size() != 7 && text.size() != 9) return std::nullopt;
  if (text[0] != '#') return std::nullopt;
  glm::vec4 c(1.0f);
  for (std::size_t i = 0; i * 2 + 1 < text.size(); ++i) {
    std::string byte(text.substr(1 + i * 2, 2));
    char* end = nullptr;
    long v = std::strtol(byte.c_str(), &end, 16);
    if (end != byte.c_str() + 2) return std::nullopt;
    c[static_cast<int>(i)] = static_cast<float>(v) / 255.0f;
  }
  return c;
}

nlohmann::json ColorProperty::valueToJson(const glm::vec4& v, const SerializeContext&) const {
  return nlohmann::json::array({v.r, v.g, v.b, v.a});
}

std::optional<std::string> ColorProperty::valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                                        glm::vec4& out) const {
  if (j.is_string()) {
    auto c = parseHexColor(j.get<std::string>());
    if (!c) return "expected a colour like \"#ff8000\", got \"" + j.get<std::string>() + "\"";
    out = *c;
    return std::nullopt;
  }
  if (!j.is_array() || (j.size() != 3 && j.size() != 4))
    return "expected a colour as [r, g, b, a] in 0..1 or \"#rrggbb\", got " + jsonTypeName(j);
  out = glm::vec4(1.0f);
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) return "expected numbers in the colour, got " + jsonTypeName(j[i]);
    if (auto err = numberFromJson<float>(j[i], out[static_cast<int>(i)])) return "colour component: " + *err;
  }
  return std::nullopt;
}

std::optional<std::string> ColorProperty::check(const glm::vec4& v) const {
  for (int i = 0; i < 4; ++i)
    if (!(v[i] >= 0.0f && v[i] <= 1.0f)) return "colour components must lie in 0..1";  // NaN fails too
  return std::nullopt;
}

glm::vec4 ColorProperty::constrain(glm::vec4 v) const {
  for (int i = 0; i < 4; ++i)
    if (std::isnan(v[i])) v[i] = get()[i];
  return glm::clamp(v, 0.0f, 1.0f);
}

void ColorProperty::accept(PropertyVisitor& v) { v.visit(*this); }

}  // namespace voxflow
