// accept() of the header-only property types, and the transfer function's
// JSON validation.
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/property_visitor.h"
#include "voxflow/properties/string_property.h"
#include "voxflow/properties/transfer_function_property.h"

namespace voxflow {

void BoolProperty::accept(PropertyVisitor& v) { v.visit(*this); }
void StringProperty::accept(PropertyVisitor& v) { v.visit(*this); }
void TransferFunctionProperty::accept(PropertyVisitor& v) { v.visit(*this); }

nlohmann::json TransferFunctionProperty::describe() const {
  auto j = ValueProperty::describe();
  j["presets"] = TransferFunction::presetNames();
  return j;
}

std::optional<std::string> TransferFunctionProperty::valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                                                   TransferFunction& out) const {
  try {
    out = j.get<TransferFunction>();
  } catch (const std::exception& e) {
    return std::string("malformed transfer function: ") + e.what();
  }
  return std::nullopt;
}

}  // namespace voxflow
