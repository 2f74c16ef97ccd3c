// The extension module voxflow._voxflow; the package voxflow (voxflow/*.py)
// re-exports it with the pure-Python parts (values, Processor base class).
#include "module/bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_voxflow, m) {
  using namespace voxflow::python;
  m.doc() = "Voxflow: dataflow volume visualization (workspaces, networks, numpy data, Python processors)";
  py::class_<Session, std::shared_ptr<Session>>(m, "_Session");
  auto session = std::make_shared<Session>();
  m.attr("_session") = session;
  bindErrors(m);
  bindData(m);
  bindNetwork(m, session);
  bindProcessors(m, session);
}
