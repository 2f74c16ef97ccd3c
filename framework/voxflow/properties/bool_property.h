#pragma once
// An on/off switch (a checkbox in the editor).
#include "voxflow/properties/value_property.h"

namespace voxflow {

class BoolProperty : public ValueProperty<bool> {
 public:
  using ValueProperty<bool>::ValueProperty;
  std::string_view typeName() const override { return "bool"; }
  void accept(PropertyVisitor& v) override;

 protected:
  nlohmann::json valueToJson(const bool& v, const SerializeContext&) const override { return v; }
  std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext&, bool& out) const override {
    if (!j.is_boolean()) return "expected true or false, got " + jsonTypeName(j);
    out = j.get<bool>();
    return std::nullopt;
  }
};

}  // namespace voxflow
