// The extension module voxflow._voxflow; the package voxflow (voxflow/*.py)
// re-exports it with the pure-Python parts (values, Processor base class).
#include <cstdint>

#include <pybind11/numpy.h>

#include "module/bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_voxflow, m) {
  using namespace voxflow::python;
  m.doc() = "Voxflow: dataflow volume visualization (workspaces, networks, numpy data, Python processors)";
  m.attr("__version__") = VOXFLOW_VERSION;
  // numpy's C API now, while importing holds the GIL alone: pybind11 sets it
  // up on first use behind a static guard, and two threads rendering at once
  // deadlocked there (one in the guard waiting for the GIL, the other holding
  // the GIL waiting for the guard).
  py::array_t<std::uint8_t>(0);
  py::class_<Session, std::shared_ptr<Session>>(m, "_Session");
  auto session = std::make_shared<Session>();
  m.attr("_session") = session;
  bindErrors(m);
  bindData(m);
  bindReading(m, session);
  bindNetwork(m, session);
  bindProcessors(m, session);
}
