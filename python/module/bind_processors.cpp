// The processor types: listing them with their documentation, loading
// plugins, and registering processors written in Python.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/json_python.h"
#include "core/property_values.h"
#include "core/python_processor.h"
#include "module/bindings.h"

namespace py = pybind11;

namespace voxflow::python {
namespace {

// What `voxflow processors` prints for a type, as a dict.
py::dict describeType(const RegisteredProcessor& entry) {
  auto proc = entry.create();
  py::dict d;
  d["type"] = entry.info->type;
  d["display_name"] = entry.info->displayName;
  d["category"] = entry.info->category;
  d["description"] = entry.info->description;
  d["origin"] = entry.origin;
  d["sink"] = entry.info->isSink;
  auto ports = [](const auto& list) {
    py::list out;
    for (auto* p : list) {
      py::dict pd;
      pd["name"] = p->name();
      pd["data_type"] = std::string(p->dataType());
      pd["description"] = p->description();
      out.append(pd);
    }
    return out;
  };
  d["inports"] = ports(proc->inports());
  d["outports"] = ports(proc->outports());
  py::list props;
  for (auto* q : proc->properties()) props.append(fromJson(q->describe()));
  d["properties"] = props;
  return d;
}

}  // namespace

void bindProcessors(py::module_& m, const std::shared_ptr<Session>& session) {
  m.def("processors", [session] {
    py::list out;
    for (auto* e : session->registry.all()) out.append(describeType(*e));
    return out;
  }, "Every processor type: type, display_name, category, description, origin, ports and properties");

  m.def("load_plugin", [session](const std::filesystem::path& path) {
    try {
      session->registry.setOrigin("plugin");
      session->plugins.load(path, session->modules);
    } catch (const std::exception& e) {
      raise(errors().voxflow, e.what());
    }
  }, py::arg("path"), "Loads a plugin library (as --plugin does)");

  m.def("_register_class", [session](py::handle cls) {
    auto type = PythonProcessorType::fromClass(cls);
    try {
      PythonProcessorType::registerInto(type, session->registry);
    } catch (const std::runtime_error& e) {
      raise(errors().network, e.what());
    }
    session->pythonClasses.push_back(py::reinterpret_borrow<py::object>(cls));
  }, py::arg("cls"));
  m.def("_registered_classes", [session] {
    py::list out;
    for (auto& c : session->pythonClasses) out.append(c);
    return out;
  }, "The Python processor classes registered so far (for programs embedding Python)");

  // What a Python processor's object uses to reach its C++ side (voxflow/processor.py).
  py::class_<PythonProcessor>(m, "_NativeProcessor")
      .def_property_readonly("id", [](const PythonProcessor& p) { return p.id(); })
      .def("input", &PythonProcessor::input, py::arg("port"))
      .def("set_output", &PythonProcessor::setOutput, py::arg("port"), py::arg("value"))
      .def("has_property", [](const PythonProcessor& p, const std::string& id) { return p.property(id) != nullptr; })
      .def("get", [](const PythonProcessor& p, const std::string& id) {
        Property* q = p.property(id);
        if (!q) throw py::attribute_error(p.info().type + " has no property '" + id + "'");
        return propertyValue(*q);
      })
      .def("set", [](PythonProcessor& p, const std::string& id, py::handle v) {
        Property* q = p.property(id);
        if (!q) throw py::attribute_error(p.info().type + " has no property '" + id + "'");
        setPropertyValue(*q, v);
      });
}

}  // namespace voxflow::python
