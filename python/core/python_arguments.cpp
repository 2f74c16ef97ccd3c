#include "core/python_arguments.h"

#include <cmath>

namespace py = pybind11;

namespace voxflow::python {

std::string pythonTypeName(py::handle value) { return py::str(py::type::of(value).attr("__name__")); }

std::string pythonRepr(py::handle value) {
  std::string r = py::repr(value);
  return r.size() > 80 ? r.substr(0, 77) + "..." : r;
}

namespace {

bool isText(py::handle v) { return py::isinstance<py::str>(v) || py::isinstance<py::bytes>(v); }

// A list, tuple or array's items (not a string, not a dict).
bool isSequence(py::handle v) {
  return !isText(v) && !py::isinstance<py::dict>(v) && PySequence_Check(v.ptr()) && py::hasattr(v, "__len__");
}

}  // namespace

double numberArgument(py::handle value, const std::string& what) {
  if (py::isinstance<py::bool_>(value) || isText(value) || value.is_none() || !PyNumber_Check(value.ptr()) ||
      PySequence_Check(value.ptr()))
    throw py::type_error(what + " must be a number, got " + pythonRepr(value) + " (" + pythonTypeName(value) + ")");
  const double d = PyFloat_AsDouble(value.ptr());
  if (d == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  return d;
}

glm::dvec3 vec3Argument(py::handle value, const std::string& what, const std::string& meaning) {
  if (!isSequence(value))
    throw py::type_error(what + " must be 3 numbers (" + meaning + "), got " + pythonRepr(value) + " (" +
                         pythonTypeName(value) + ")");
  if (py::len(value) != 3)
    throw py::value_error(what + " must be 3 numbers (" + meaning + "), got " + std::to_string(py::len(value)) + ": " +
                          pythonRepr(value));
  glm::dvec3 v;
  for (int a = 0; a < 3; ++a) v[a] = numberArgument(value[py::int_(a)], what + "[" + std::to_string(a) + "]");
  return v;
}

glm::dmat3 mat3Argument(py::handle value, const std::string& what) {
  auto refuse = [&] {
    throw py::value_error(what + " must be a 3 x 3 matrix of numbers (columns: the unit directions of the x, y and z "
                          "voxel axes), got " + pythonRepr(value));
  };
  if (!isSequence(value)) refuse();
  if (py::len(value) != 3) refuse();
  glm::dmat3 m;
  for (int r = 0; r < 3; ++r) {
    py::object row = value[py::int_(r)];
    if (!isSequence(row) || py::len(row) != 3) refuse();
    for (int c = 0; c < 3; ++c) {
      m[c][r] = numberArgument(row[py::int_(c)], what + "[" + std::to_string(r) + "][" + std::to_string(c) + "]");
      if (!std::isfinite(m[c][r])) refuse();
    }
  }
  return m;
}

long long integerArgument(py::handle value, const std::string& what) {
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    throw py::type_error(what + " must be a whole number, got " + pythonRepr(value) + " (" + pythonTypeName(value) + ")");
  const long long i = PyLong_AsLongLong(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr())).ptr());
  if (i == -1 && PyErr_Occurred()) throw py::error_already_set();
  return i;
}

std::pair<int, int> imageSizeArgument(py::handle value, int maxSide) {
  const std::string expected = "size must be (width, height): two whole numbers of pixels in 1.." + std::to_string(maxSide);
  if (!isSequence(value) || py::len(value) != 2)
    throw py::type_error(expected + ", got " + pythonRepr(value) + " (" + pythonTypeName(value) + ")");
  int out[2];
  for (int a = 0; a < 2; ++a) {
    py::object v = value[py::int_(a)];
    if (py::isinstance<py::bool_>(v) || !PyIndex_Check(v.ptr()))
      throw py::type_error(expected + ", got " + pythonRepr(value) + " (" + std::string(a ? "height" : "width") +
                           " " + pythonRepr(v) + " is not a whole number)");
    const long long n = integerArgument(v, a ? "height" : "width");
    if (n < 1 || n > maxSide) throw py::value_error(expected + ", got " + pythonRepr(value));
    out[a] = static_cast<int>(n);
  }
  return {out[0], out[1]};
}

}  // namespace voxflow::python
