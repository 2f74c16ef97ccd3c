#pragma once
// Python values <-> the JSON form of properties. Every property converts
// through its own toJson/fromJson, so this is the only conversion there is:
// each property type works from Python, and a refused value is refused with
// the property's own message.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "voxflow/properties/shortest_float.h"  // shortestDouble

namespace voxflow::python {

// None, bool, int, float, str, lists/tuples, dicts with string keys, numpy
// arrays and scalars, and any object with a to_json() method (Camera,
// TransferFunction). Throws pybind11::type_error naming what did not convert.
nlohmann::json toJson(pybind11::handle value);
// Objects become dicts, arrays lists. With `float32`, the JSON holds values
// of float32 properties: the framework's write them as their shortest
// decimals already, but a plugin's property type may widen them to double
// as nlohmann does (0.2f is 0.20000000298023224); each number exactly a
// float32 becomes the shortest decimal that reads back as that float32
// (0.2), so what Python reads equals what it wrote either way.
pybind11::object fromJson(const nlohmann::json& value, bool float32 = false);

}  // namespace voxflow::python
