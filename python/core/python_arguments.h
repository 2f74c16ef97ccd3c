#pragma once
// Arguments checked by hand where pybind11's own conversion would answer a
// wrong value with "incompatible function arguments" or "Unable to cast
// Python instance": each refusal says what was expected, what was given
// and for which argument (a TypeError for a wrong kind of value, a
// ValueError for a right kind with a wrong size or range).
#include <string>
#include <utility>

#include <glm/glm.hpp>
#include <pybind11/pybind11.h>

namespace voxflow::python {

// The type's name of a Python value ("float", "NoneType", "str").
std::string pythonTypeName(pybind11::handle value);
// repr(value), cut to a readable length.
std::string pythonRepr(pybind11::handle value);

// A real number (int, float, numpy scalar; not bool or str).
double numberArgument(pybind11::handle value, const std::string& what);
// Three real numbers (a tuple, list or numpy array) for `what`
// ("spacing"); `meaning` says what they are ("mm per voxel along x, y, z").
glm::dvec3 vec3Argument(pybind11::handle value, const std::string& what, const std::string& meaning);
// A 3 x 3 matrix of finite numbers (nested sequences or an array).
glm::dmat3 mat3Argument(pybind11::handle value, const std::string& what);
// A whole number (int or numpy integer; not bool, not 2.0).
long long integerArgument(pybind11::handle value, const std::string& what);
// (width, height) of an image in pixels, each whole and in 1..maxSide.
std::pair<int, int> imageSizeArgument(pybind11::handle value, int maxSide);

}  // namespace voxflow::python
