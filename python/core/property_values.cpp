#include "core/property_values.h"

#include "core/json_python.h"
#include "voxflow/graph/processor.h"

namespace py = pybind11;

namespace voxflow::python {

std::string propertyPath(const Property& property) {
  return property.owner() ? property.owner()->id() + "." + property.id() : property.id();
}

py::object propertyValue(const Property& property) {
  const nlohmann::json j = property.toJson();
  const std::string_view type = property.typeName();
  if (type == "camera" || type == "transfer_function") {
    // The nicer types are plain Python classes of the package (voxflow/values.py).
    auto values = py::module_::import("voxflow.values");
    return values.attr(type == "camera" ? "Camera" : "TransferFunction").attr("from_json")(fromJson(j));
  }
  if (j.is_array()) return py::tuple(fromJson(j));  // vectors and colours
  return fromJson(j);
}

void setPropertyValue(Property& property, py::handle value) {
  // Transfer functions also take a list of (position, colour) pairs.
  if (property.typeName() == "transfer_function" && (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) &&
      py::len(value) > 0 && !py::isinstance<py::dict>(value[py::int_(0)])) {
    py::object tf = py::module_::import("voxflow.values").attr("TransferFunction")(value);
    if (auto err = property.fromJson(toJson(tf))) throw PropertyValueError(propertyPath(property) + ": " + *err);
    return;
  }
  if (auto err = property.fromJson(toJson(value))) throw PropertyValueError(propertyPath(property) + ": " + *err);
}

}  // namespace voxflow::python
