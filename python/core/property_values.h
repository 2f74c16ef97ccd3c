#pragma once
// A property's value as a Python value, through its JSON form: vectors and
// colours become tuples, cameras voxflow.Camera, transfer functions
// voxflow.TransferFunction; setting accepts the same (or plain JSON-like
// values) and is refused with the property's own message.
#include <stdexcept>

#include <pybind11/pybind11.h>

#include "voxflow/properties/property.h"

namespace voxflow::python {

// A refused value: "raycaster.mode: 'foo' is not an option (choose one of: dvr, mip, iso)".
class PropertyValueError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

pybind11::object propertyValue(const Property& property);
// Whether the property's numbers are float32 (float, vecN, color, camera,
// transfer_function): read back as their shortest decimals (json_python.h).
bool holdsFloat32(const Property& property);
// Throws PropertyValueError (refused) or pybind11::type_error (not convertible).
void setPropertyValue(Property& property, pybind11::handle value);
// "source.phantom" (or the bare id outside a network).
std::string propertyPath(const Property& property);

}  // namespace voxflow::python
