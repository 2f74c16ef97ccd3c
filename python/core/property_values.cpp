#include "core/property_values.h"

#include <cmath>
#include <limits>

#include "core/json_python.h"
#include "voxflow/graph/processor.h"

namespace py = pybind11;

namespace voxflow::python {

std::string propertyPath(const Property& property) {
  return property.owner() ? property.owner()->id() + "." + property.id() : property.id();
}

bool holdsFloat32(const Property& property) {
  // The framework's property types whose numbers are float (numeric_property.h,
  // color, camera, transfer function); a plugin's type may hold doubles and
  // keeps its numbers as they are.
  static constexpr std::string_view kinds[] = {"float", "vec2", "vec3", "vec4", "color", "camera", "transfer_function"};
  const std::string_view type = property.typeName();
  for (auto k : kinds)
    if (type == k) return true;
  return false;
}

py::object propertyValue(const Property& property) {
  const nlohmann::json j = property.toJson();
  const std::string_view type = property.typeName();
  const bool float32 = holdsFloat32(property);
  if (type == "camera" || type == "transfer_function") {
    // The nicer types are plain Python classes of the package (voxflow/values.py).
    auto values = py::module_::import("voxflow.values");
    return values.attr(type == "camera" ? "Camera" : "TransferFunction").attr("from_json")(fromJson(j, float32));
  }
  if (j.is_array()) return py::tuple(fromJson(j, float32));  // vectors and colours
  return fromJson(j, float32);
}

namespace {

// A float32 property's value from Python, each number rounded to float32
// first, as storing it would: 0.1 (a double) is then the 0.1f the range
// check compares with, so the minimum Python reads back (0.1) is accepted.
// Numbers beyond float32 are left for the property to refuse.
void roundToFloat32(nlohmann::json& j) {
  if (j.is_number_float()) {
    const double d = j.get<double>();
    if (std::isfinite(d) && std::fabs(d) <= static_cast<double>(std::numeric_limits<float>::max()))
      j = static_cast<double>(static_cast<float>(d));
  } else if (j.is_array() || j.is_object()) {
    for (auto& v : j) roundToFloat32(v);
  }
}

// Sets `j`, rounded for a float32 property; a refusal is worded with the
// numbers as given (rounding never turns an accepted value into a refused
// one: the range's ends are float32 values themselves).
void setFromJson(Property& property, const nlohmann::json& j) {
  std::optional<std::string> err;
  if (holdsFloat32(property)) {
    nlohmann::json rounded = j;
    roundToFloat32(rounded);
    err = property.fromJson(rounded);
    if (err) {
      if (auto asGiven = property.fromJson(j)) err = asGiven;
      else err.reset();
    }
  } else {
    err = property.fromJson(j);
  }
  if (err) throw PropertyValueError(propertyPath(property) + ": " + *err);
}

}  // namespace

void setPropertyValue(Property& property, py::handle value) {
  // Transfer functions also take a list of (position, colour) pairs.
  if (property.typeName() == "transfer_function" && (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) &&
      py::len(value) > 0 && !py::isinstance<py::dict>(value[py::int_(0)])) {
    py::object tf = py::module_::import("voxflow.values").attr("TransferFunction")(value);
    setFromJson(property, toJson(tf));
    return;
  }
  setFromJson(property, toJson(value));
}

}  // namespace voxflow::python
