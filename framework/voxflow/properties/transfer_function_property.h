#pragma once
// A transfer function (the transfer function editor in the editor). JSON: an
// array of {"pos", "color"} keys, or a preset name ("ct-bone").
#include "voxflow/properties/transfer_function.h"
#include "voxflow/properties/value_property.h"

namespace voxflow {

class TransferFunctionProperty : public ValueProperty<TransferFunction> {
 public:
  using ValueProperty<TransferFunction>::ValueProperty;
  std::string_view typeName() const override { return "transfer_function"; }
  void accept(PropertyVisitor& v) override;
  nlohmann::json describe() const override;

 protected:
  nlohmann::json valueToJson(const TransferFunction& v, const SerializeContext&) const override { return v; }
  std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                           TransferFunction& out) const override;
};

}  // namespace voxflow
