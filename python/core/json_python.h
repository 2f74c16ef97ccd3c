#pragma once
// Python values <-> the JSON form of properties. Every property converts
// through its own toJson/fromJson, so this is the only conversion there is:
// each property type works from Python, and a refused value is refused with
// the property's own message.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace voxflow::python {

// None, bool, int, float, str, lists/tuples, dicts with string keys, numpy
// arrays and scalars, and any object with a to_json() method (Camera,
// TransferFunction). Throws pybind11::type_error naming what did not convert.
nlohmann::json toJson(pybind11::handle value);
// Objects become dicts, arrays lists.
pybind11::object fromJson(const nlohmann::json& value);

}  // namespace voxflow::python
