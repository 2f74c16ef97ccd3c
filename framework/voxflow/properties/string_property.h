#pragma once
// Free text (a text field in the editor).
#include "voxflow/properties/value_property.h"

namespace voxflow {

class StringProperty : public ValueProperty<std::string> {
 public:
  using ValueProperty<std::string>::ValueProperty;
  std::string_view typeName() const override { return "string"; }
  void accept(PropertyVisitor& v) override;

 protected:
  nlohmann::json valueToJson(const std::string& v, const SerializeContext&) const override { return v; }
  std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                           std::string& out) const override {
    if (!j.is_string()) return "expected a string, got " + jsonTypeName(j);
    out = j.get<std::string>();
    return std::nullopt;
  }
};

}  // namespace voxflow
