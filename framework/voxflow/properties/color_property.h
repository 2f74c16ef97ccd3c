#pragma once
// An RGBA colour with components in [0,1] (a colour picker in the editor).
// JSON: [r, g, b, a], [r, g, b] (opaque) or "#rrggbb" / "#rrggbbaa".
#include <glm/glm.hpp>

#include "voxflow/properties/value_property.h"

namespace voxflow {

class ColorProperty : public ValueProperty<glm::vec4> {
 public:
  using ValueProperty<glm::vec4>::ValueProperty;
  std::string_view typeName() const override { return "color"; }
  void accept(PropertyVisitor& v) override;

 protected:
  nlohmann::json valueToJson(const glm::vec4& v, const SerializeContext&) const override;
  std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                           glm::vec4& out) const override;
  std::optional<std::string> check(const glm::vec4& v) const override;
  // Clamps into 0..1; a NaN component keeps the current one.
  glm::vec4 constrain(glm::vec4 v) const override;
};

// "#ff8000" or "#ff800080" to a colour; nullopt when malformed.
std::optional<glm::vec4> parseHexColor(std::string_view text);

}  // namespace voxflow
