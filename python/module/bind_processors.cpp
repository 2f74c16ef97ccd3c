// The processor types: listing them with their documentation, loading
// plugins, and registering processors written in Python.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/json_python.h"
#include "core/property_values.h"
#include "core/python_processor.h"
#include "module/bindings.h"
#include "voxflow/composite/composite_processor.h"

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
  for (auto* q : proc->properties()) props.append(fromJson(q->describe(), holdsFloat32(*q)));
  d["properties"] = props;
  return d;
}

// Puts a processor of the slot's new type where each processor of type
// `type` is in `net` (and inside its composites): same id, connections,
// links and property values where the new class still has them. Returns
// the ids re-created; `lost` gets what could not be carried over.
void recreateIn(Network& net, const std::string& prefix, const PythonTypeSlot& slot, std::vector<std::string>& ids,
                std::vector<std::string>& lost) {
  std::vector<std::string> targets;
  for (const auto& p : net.processors()) {
    if (auto* c = dynamic_cast<CompositeProcessor*>(p.get())) recreateIn(c->inner(), prefix + p->id() + "/", slot, ids, lost);
    if (dynamic_cast<PythonProcessor*>(p.get()) && p->info().type == slot.info.type) targets.push_back(p->id());
  }
  for (const auto& id : targets) {
    Processor& old = *net.find(id);
    auto fresh = std::make_unique<PythonProcessor>(slot.type);
    for (Property* q : old.properties()) {
      if (q->isDefault()) continue;  // a changed default of the new class applies
      Property* now = fresh->property(q->id());
      if (!now) {
        lost.push_back(prefix + id + "." + q->id() + ": the new class has no such property (its value is dropped)");
      } else if (auto why = now->fromJson(q->toJson())) {
        lost.push_back(prefix + id + "." + q->id() + ": " + *why + " (the new default is kept)");
      }
    }
    fresh->editorData() = old.editorData();
    for (auto& why : net.replace(id, std::move(fresh))) lost.push_back(std::move(why));
    ids.push_back(prefix + id);
  }
}

// The file a Python class was defined in, so a saved workspace can name
// the --python file its processors need; empty for a class typed into an
// interpreter or a notebook cell (no file that another process could run).
std::filesystem::path sourceFileOf(py::handle cls) {
  try {
    py::object file = py::module_::import("inspect").attr("getsourcefile")(cls);
    if (file.is_none()) return {};
    std::filesystem::path path = py::str(file).cast<std::string>();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return {};
    if (path.string().find("ipykernel") != std::string::npos) return {};  // a notebook cell's temporary file
    return std::filesystem::absolute(path);
  } catch (const py::error_already_set&) {
    return {};
  }
}

}  // namespace

void registerPythonClass(Session& session, py::handle cls) {
  auto type = PythonProcessorType::fromClass(cls);
  const std::string name = type->info().type;
  auto known = session.pythonTypes.find(name);
  if (known == session.pythonTypes.end()) {
    auto slot = std::make_shared<PythonTypeSlot>(PythonTypeSlot{type->info(), type});
    session.registry.setOrigin("python", sourceFileOf(cls));
    if (!session.registry.add(slot->info, [slot] { return std::make_unique<PythonProcessor>(slot->type); })) {
      const auto* entry = session.registry.find(name);
      raise(errors().network, "a processor type '" + name + "' is already registered" +
                                  (entry ? " by module '" + entry->origin + "'" : std::string()) +
                                  ": name the Python class differently (or set its `type`)");
    }
    session.pythonTypes.emplace(name, slot);
    session.pythonClasses.push_back(py::reinterpret_borrow<py::object>(cls));
    return;
  }
  // Registered again (a notebook cell run twice): the new class replaces
  // the old one for new processors, and the processors made from the old
  // one are re-created from the new one, so the network runs the new code.
  PythonTypeSlot& slot = *known->second;
  for (auto& c : session.pythonClasses)
    if (c.is(slot.type->pythonClass())) c = py::reinterpret_borrow<py::object>(cls);
  slot.type = type;
  slot.info = type->info();
  std::vector<std::string> ids, lost;
  for (const auto& net : session.openNetworks()) {
    const std::string prefix = net->path.empty() ? "" : net->path.filename().string() + ": ";
    py::gil_scoped_release release;  // a running evaluation finishes first; the new objects take the GIL
    session.withContext(false, [&](EvaluationContext&) { recreateIn(*net->network, prefix, slot, ids, lost); });
  }
  std::string message = "processor type '" + name + "' registered again: the new class replaces the old one";
  if (ids.empty()) {
    message += " (no open network has one)";
  } else {
    message += "; re-created: ";
    for (std::size_t i = 0; i < ids.size(); ++i) message += (i ? ", " : "") + ids[i];
  }
  for (const auto& l : lost) message += "\n  " + l;
  if (PyErr_WarnEx(errors().warning.ptr(), message.c_str(), 2) < 0) throw py::error_already_set();
}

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

  m.def("_register_class", [session](py::handle cls) { registerPythonClass(*session, cls); }, py::arg("cls"));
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
