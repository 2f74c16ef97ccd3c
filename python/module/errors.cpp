// The module's exceptions. C++ refusals map onto them with their message
// unchanged: NetworkError (a refused connect/add), PropertyError (a refused
// value; also a ValueError), WorkspaceError (a file that does not load),
// RenderError (a canvas without an image), ReadError (a volume file that
// does not read).
#include "core/property_values.h"
#include "module/bindings.h"

namespace py = pybind11;

namespace voxflow::python {
namespace {
Errors* gErrors = nullptr;  // created once at import; classes live as long as the module
}

const Errors& errors() { return *gErrors; }

void raise(const py::object& type, const std::string& message) {
  PyErr_SetString(type.ptr(), message.c_str());
  throw py::error_already_set();
}

void bindErrors(py::module_& m) {
  gErrors = new Errors();
  auto make = [&](const char* name, py::handle base, const char* doc) {
    py::object cls = py::reinterpret_steal<py::object>(
        PyErr_NewExceptionWithDoc((std::string("voxflow.") + name).c_str(), doc, base.ptr(), nullptr));
    m.attr(name) = cls;
    return cls;
  };
  gErrors->voxflow = make("VoxflowError", PyExc_RuntimeError, "Base of every error voxflow raises.");
  gErrors->network = make("NetworkError", gErrors->voxflow, "The network refused a change (add, connect, link).");
  gErrors->workspace = make("WorkspaceError", gErrors->voxflow, "A workspace file does not load or save.");
  py::object bases = py::make_tuple(gErrors->voxflow, py::handle(PyExc_ValueError));
  gErrors->property = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("voxflow.PropertyError", "A property refused a value.", bases.ptr(), nullptr));
  m.attr("PropertyError") = gErrors->property;
  gErrors->render = make("RenderError", gErrors->voxflow, "A canvas got no image (the message says why).");
  gErrors->read = make("ReadError", gErrors->voxflow,
                       "A volume file or folder does not read (the message names it and says why).");
  gErrors->warning = make("VoxflowWarning", PyExc_UserWarning,
                          "Something voxflow did that you may not expect (a processor type registered again).");

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const NetworkError& e) {
      PyErr_SetString(gErrors->network.ptr(), e.what());
    } catch (const PropertyValueError& e) {
      PyErr_SetString(gErrors->property.ptr(), e.what());
    }
  });
}

}  // namespace voxflow::python
