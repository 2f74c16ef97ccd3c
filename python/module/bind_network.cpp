// voxflow.Network (also what voxflow.load returns) and the processor handles
// it gives out: building, wiring, properties, evaluation and rendering.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "base/canvas/canvas.h"
#include "core/data_arrays.h"
#include "core/json_python.h"
#include "core/property_values.h"
#include "core/python_processor.h"
#include "core/volume_input.h"
#include "module/bindings.h"
#include "voxflow/composite/composite.h"
#include "voxflow/composite/composite_processor.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/composite/grouping.h"
#include "voxflow/workspace/missing_processor.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/gl/errors.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/ports/volume_sequence_port.h"
#include "voxflow/workspace/workspace.h"

namespace py = pybind11;

namespace voxflow::python {

PyNetwork::~PyNetwork() {
  // GL objects of the processors are freed with the context current; the
  // lock is taken without the GIL so a running evaluation can finish.
  auto drop = [&] {
    session->withContext(false, [&](EvaluationContext&) { network.reset(); });
  };
  if (Py_IsInitialized() && PyGILState_Check()) {
    py::gil_scoped_release release;
    drop();
  } else {
    drop();
  }
}

Processor& ProcessorHandle::get() const {
  if (Processor* p = net->network->find(id)) return *p;
  raise(errors().network, "no processor '" + id + "' in the network (it was removed)");
}

namespace {

std::string idList(const Network& net) {
  std::string s;
  for (auto& p : net.processors()) s += (s.empty() ? "" : ", ") + p->id();
  return s.empty() ? "none" : s;
}

Property& propertyOf(const ProcessorHandle& h, const std::string& name, bool attribute) {
  Processor& p = h.get();
  if (Property* prop = p.property(name)) return *prop;
  std::string known;
  for (auto* q : p.properties()) known += (known.empty() ? "" : ", ") + q->id();
  const std::string msg = p.info().type + " '" + p.id() + "' has no property '" + name + "' (it has: " +
                          (known.empty() ? "none" : known) + ")";
  if (attribute) throw py::attribute_error(msg);
  throw py::key_error(msg);
}

py::object outputOf(Outport& out) {
  if (auto* p = dynamic_cast<ImageOutport*>(&out)) return p->data() ? py::cast(PyImage{p->data()}) : py::none();
  if (auto* p = dynamic_cast<VolumeOutport*>(&out)) return p->data() ? py::cast(PyVolume{p->data()}) : py::none();
  if (auto* p = dynamic_cast<VolumeSequenceOutport*>(&out))
    return p->data() ? py::cast(PySequence{p->data()}) : py::none();
  return py::none();
}

std::vector<Processor*> evaluate(PyNetwork& n) {
  std::vector<Processor*> ran;
  {
    py::gil_scoped_release release;  // Python processors take it back while they run
    n.session->withContext(true, [&](EvaluationContext& ctx) { ran = Evaluator(*n.network).evaluate(ctx).ran; });
  }
  return ran;
}

std::vector<std::string> ids(const std::vector<Processor*>& ps) {
  std::vector<std::string> out;
  for (auto* p : ps) out.push_back(p->id());
  return out;
}

// Why a canvas got no image, as `voxflow render` prints it.
std::string explainFailure(Network& net, const Canvas& canvas) {
  std::string s = "canvas '" + canvas.id() + "' has no image: " + canvas.status().toString();
  for (auto* p : Evaluator(net).order()) {
    auto status = p->status();
    if (!status.isReady() && p != &canvas) s += "\n  " + p->id() + " (" + p->info().type + "): " + status.toString();
  }
  return s;
}

PyImage render(PyNetwork& n, const std::string& canvasId, std::optional<std::pair<int, int>> size, bool floatColor) {
  auto* canvas = dynamic_cast<Canvas*>(n.network->find(canvasId));
  if (!canvas) {
    std::string canvases;
    for (auto& p : n.network->processors())
      if (dynamic_cast<Canvas*>(p.get())) canvases += (canvases.empty() ? "" : ", ") + p->id();
    raise(errors().render, "no canvas '" + canvasId + "' (the network's canvases: " +
                               (canvases.empty() ? "none" : canvases) + ")");
  }
  // Waited for without the GIL, so the render that holds it can finish.
  std::unique_lock<std::mutex> lock(n.renderMutex, std::defer_lock);
  {
    py::gil_scoped_release release;
    lock.lock();
  }
  if (size) {
    if (size->first < 1 || size->second < 1 || size->first > 8192 || size->second > 8192)
      throw py::value_error("size must be (width, height) in 1..8192, got (" + std::to_string(size->first) + ", " +
                            std::to_string(size->second) + ")");
    canvas->setSize({size->first, size->second});
  }
  try {
    evaluate(n);
  } catch (const gl::Unavailable& e) {
    raise(errors().render, e.what());
  }
  auto image = canvas->image();
  if (!image) raise(errors().render, explainFailure(*n.network, *canvas));
  return PyImage{image, floatColor};
}

py::object animationOf(const PyNetwork& n) {
  if (!n.animation) return py::none();
  return fromJson(nlohmann::json::parse(animation::animationToJson(*n.animation).dump()));
}

void setAnimation(PyNetwork& n, py::handle value) {
  if (value.is_none()) {
    n.animation.reset();
    return;
  }
  std::vector<Problem> problems;
  auto anim = animation::animationFromJson(toJson(value), problems);
  animation::checkAnimation(anim, *n.network, problems);
  if (!problems.empty()) {
    std::string msg = "the animation does not fit this network:";
    for (const auto& p : problems) msg += "\n  " + p.toString();
    raise(errors().workspace, msg);
  }
  n.animation = std::move(anim);
}

PyImage renderFrame(PyNetwork& n, int frame, const std::string& canvasId, std::optional<std::pair<int, int>> size,
                    bool floatColor) {
  if (!n.animation) raise(errors().render, "the network has no animation (set ws.animation first)");
  if (frame < 0) throw py::value_error("frame must be >= 0, got " + std::to_string(frame));
  try {
    animation::applyAnimationFrame(*n.animation, *n.network, frame);
  } catch (const std::runtime_error& e) {
    raise(errors().render, e.what());
  }
  return render(n, canvasId, size, floatColor);
}

std::shared_ptr<PyNetwork> load(const std::shared_ptr<Session>& session, const std::filesystem::path& file) {
  auto loaded = loadWorkspace(file, session->registry);
  if (!loaded.ok()) {
    std::string msg = file.string() + " does not load:";
    for (const auto& p : loaded.problems) msg += "\n  " + p.toString();
    raise(errors().workspace, msg);
  }
  auto net = std::make_shared<PyNetwork>(session);
  net->network = std::move(loaded.network);
  net->animation = std::move(loaded.animation);
  net->path = file;
  return net;
}

py::dict describeHandle(const ProcessorHandle& h) {
  Processor& p = h.get();
  py::dict d;
  d["id"] = p.id();
  d["type"] = p.info().type;
  py::list props;
  for (auto* q : p.properties()) props.append(fromJson(q->describe()));
  d["properties"] = props;
  return d;
}

}  // namespace

void bindNetwork(py::module_& m, const std::shared_ptr<Session>& session) {
  py::class_<ProcessorHandle>(m, "ProcessorHandle", R"(A processor of a network, by id.

Properties read and write as attributes or items (h.mode = "mip",
h["mode"]); a refused value raises PropertyError with the property's message.)")
      .def_property_readonly("id", [](const ProcessorHandle& h) { return h.get().id(); })
      .def_property_readonly("type", [](const ProcessorHandle& h) { return h.get().info().type; })
      .def_property_readonly("properties", [](const ProcessorHandle& h) {
        std::vector<std::string> out;
        for (auto* q : h.get().properties()) out.push_back(q->id());
        return out;
      })
      .def_property_readonly("inports", [](const ProcessorHandle& h) {
        std::vector<std::string> out;
        for (auto* q : h.get().inports()) out.push_back(q->name());
        return out;
      })
      .def_property_readonly("outports", [](const ProcessorHandle& h) {
        std::vector<std::string> out;
        for (auto* q : h.get().outports()) out.push_back(q->name());
        return out;
      })
      .def_property_readonly("status", [](const ProcessorHandle& h) { return h.get().status().toString(); },
                             "'ready', 'not ready: ...' or 'error: ...'")
      .def_property_readonly("error", [](const ProcessorHandle& h) -> std::optional<std::string> {
        auto s = h.get().status();
        if (s.isError()) return s.reason();
        return std::nullopt;
      }, "The message of the last run's error, or None")
      .def_property_readonly("run_count", [](const ProcessorHandle& h) { return h.get().stats().runCount; })
      .def_property_readonly("instance", [](const ProcessorHandle& h) -> py::object {
        if (auto* p = dynamic_cast<PythonProcessor*>(&h.get())) return p->instance();
        return py::none();
      }, "The Python object of a processor written in Python, else None")
      .def("describe", &describeHandle, "Every property's id, type, default, range or options")
      .def_property_readonly("inner", [](const ProcessorHandle& h) -> std::optional<std::vector<std::string>> {
        const auto* c = dynamic_cast<const CompositeProcessor*>(&h.get());
        if (!c) return std::nullopt;
        std::vector<std::string> ids;
        for (const auto& p : c->inner().processors()) ids.push_back(p->id() + " (" + p->info().type + ")");
        return ids;
      }, "A composite's inner processors as 'id (Type)' (MotionEdges, SplitView, a group); None for others")
      .def_property_readonly("missing", [](const ProcessorHandle& h) -> std::optional<std::string> {
        if (const auto* m = dynamic_cast<const MissingProcessor*>(&h.get())) return m->status().reason();
        return std::nullopt;
      }, "For a placeholder of a type no loaded plugin provides: why (the type and plugin); else None")
      .def("reset", [](const ProcessorHandle& h, const std::string& name) { propertyOf(h, name, false).resetToDefault(); },
           py::arg("property"), "Sets a property back to its default")
      .def("output", [](const ProcessorHandle& h, const std::string& port) {
        Outport* out = h.get().outport(port);
        if (!out) throw py::key_error(h.get().info().type + " '" + h.id + "' has no outport '" + port + "'");
        return outputOf(*out);
      }, py::arg("port"), "The data on an outport after evaluation (Image, Volume, VolumeSequence or None)")
      .def("set_volume", [](const ProcessorHandle& h, py::handle data, py::handle spacing, py::handle modelToWorld,
                            py::handle times) {
        auto* input = dynamic_cast<VolumeInput*>(&h.get());
        if (!input) throw py::type_error("set_volume needs a VolumeInput, '" + h.id + "' is a " + h.get().info().type);
        std::optional<glm::mat4> m2w;
        if (!modelToWorld.is_none()) m2w = matrixFrom(modelToWorld);
        auto sp = spacing.cast<std::vector<float>>();
        if (sp.size() != 3) throw py::value_error("spacing needs 3 numbers (x, y, z)");
        const glm::vec3 s(sp[0], sp[1], sp[2]);
        if (py::isinstance<PySequence>(data)) {
          input->setSequence(data.cast<const PySequence&>().sequence);
        } else if (py::isinstance<PyVolume>(data)) {
          auto v = data.cast<const PyVolume&>().volume;
          input->setSequence(std::make_shared<VolumeSequence>(std::vector<std::shared_ptr<const Volume>>{v},
                                                              std::vector<double>{0.0}));
        } else if (py::isinstance<py::list>(data) || py::isinstance<py::tuple>(data)) {
          input->setSequence(sequenceFrom(data, s, m2w, times));
        } else {
          std::shared_ptr<const Volume> v = volumeFromArray(data, s, m2w);
          input->setSequence(std::make_shared<VolumeSequence>(std::vector<std::shared_ptr<const Volume>>{v},
                                                              std::vector<double>{0.0}));
        }
      }, py::arg("data"), py::arg("spacing") = py::make_tuple(1.0, 1.0, 1.0), py::arg("model_to_world") = py::none(),
         py::arg("times") = py::none(),
         "Gives a VolumeInput its data: a Volume, a VolumeSequence, a 3-D array or a list of them (a time series)")
      .def("__getitem__", [](const ProcessorHandle& h, const std::string& name) {
        return propertyValue(propertyOf(h, name, false));
      })
      .def("__setitem__", [](const ProcessorHandle& h, const std::string& name, py::handle v) {
        setPropertyValue(propertyOf(h, name, false), v);
      })
      .def("__getattr__", [](const ProcessorHandle& h, const std::string& name) {
        return propertyValue(propertyOf(h, name, true));
      })
      .def("__setattr__", [](const ProcessorHandle& h, const std::string& name, py::handle v) {
        setPropertyValue(propertyOf(h, name, true), v);
      })
      .def("__dir__", [](const ProcessorHandle& h) {
        std::vector<std::string> out{"id", "type", "properties", "inports", "outports", "status", "error",
                                     "run_count", "instance", "describe", "reset", "output", "set_volume"};
        for (auto* q : h.get().properties()) out.push_back(q->id());
        return out;
      })
      .def("__repr__", [](const ProcessorHandle& h) {
        return "<voxflow processor '" + h.id + "' (" + h.get().info().type + ")>";
      });

  py::class_<PyNetwork, std::shared_ptr<PyNetwork>>(m, "Network", R"(A network of processors (a workspace).

Build one (Network(), add, connect) or load one (voxflow.load). Refused
changes raise NetworkError with the network's message.)")
      .def(py::init([session] { return std::make_shared<PyNetwork>(session); }))
      .def_property_readonly("path", [](const PyNetwork& n) -> std::optional<std::string> {
        if (n.path.empty()) return std::nullopt;
        return n.path.string();
      }, "The workspace file it was loaded from or last saved to, or None")
      .def("add", [](std::shared_ptr<PyNetwork> n, const std::string& type, const std::string& id) {
        auto proc = n->session->registry.create(type);
        if (!proc) {
          std::string known;
          for (auto* e : n->session->registry.all()) known += (known.empty() ? "" : ", ") + e->info->type;
          raise(errors().network, "unknown processor type '" + type + "' (known: " + known + ")");
        }
        Processor& p = n->network->add(std::move(proc), id);
        return ProcessorHandle{n, p.id()};
      }, py::arg("type"), py::arg("id") = "", "Adds a processor of a registered type; an empty id picks one")
      .def_property(
          "time",
          [](const PyNetwork& n) -> std::optional<int> {
            for (Property* p : n.network->timeProperties())
              if (auto* i = dynamic_cast<IntProperty*>(p)) return i->get();
            return std::nullopt;
          },
          [](PyNetwork& n, int step) {
            n.session->withContext(false, [&](EvaluationContext&) { n.network->setTime(step); });
          },
          "The network's time step: what the editor's slider moves (every time target is set); None when "
          "nothing drives time")
      .def_property(
          "time_targets",
          [](const PyNetwork& n) {
            std::vector<std::string> out;
            for (Property* p : n.network->timeProperties())
              out.push_back((p->owner() ? p->owner()->id() : std::string("?")) + "." + p->id());
            return out;
          },
          [](PyNetwork& n, const std::vector<std::string>& paths) {
            std::vector<PropertyPath> targets;
            for (const auto& path : paths) {
              const auto dot = path.rfind('.');
              Property* p = dot == std::string::npos ? nullptr : n.network->findProperty(path);
              if (!dynamic_cast<IntProperty*>(p))
                raise(errors().network, "time target '" + path + "' is not an int property (PROCESSOR.PROPERTY)");
              targets.push_back({path.substr(0, dot), path.substr(dot + 1)});
            }
            n.network->setTimeTargets(std::move(targets));
          },
          "The int properties the time drives, as 'proc.prop' (saved with the workspace when set)")
      .def("group", [](std::shared_ptr<PyNetwork> n, const std::vector<std::string>& ids, const std::string& id) {
        Composite* made = nullptr;
        n->session->withContext(false, [&](EvaluationContext&) { made = &groupIntoComposite(*n->network, ids, id); });
        return ProcessorHandle{n, made->id()};
      }, py::arg("ids"), py::arg("id") = "",
         "Groups processors into one Composite (as the editor's Group): same picture, one node; returns it")
      .def("ungroup", [](PyNetwork& n, const std::string& id) {
        std::vector<std::string> ids;
        n.session->withContext(false, [&](EvaluationContext&) { ids = ungroupComposite(*n.network, id); });
        return ids;
      }, py::arg("id"), "Puts a composite's inside back into the network; returns the processors' new ids")
      .def("remove", [](PyNetwork& n, const std::string& id) {
        if (!n.network->find(id)) raise(errors().network, "no processor '" + id + "' (the network has: " + idList(*n.network) + ")");
        n.session->withContext(false, [&](EvaluationContext&) { n.network->remove(id); });
      }, py::arg("id"))
      .def("connect", [](PyNetwork& n, const std::string& from, const std::string& to) { n.network->connect(from, to); },
           py::arg("from_port"), py::arg("to_port"), "connect('source.volume', 'raycaster.volume')")
      .def("disconnect", [](PyNetwork& n, const std::string& from, const std::string& to) {
        Outport* o = n.network->findOutport(from);
        Inport* i = n.network->findInport(to);
        if (!o || !i || !n.network->isConnected(*o, *i))
          raise(errors().network, from + " is not connected to " + to);
        n.network->disconnect(*o, *i);
      }, py::arg("from_port"), py::arg("to_port"))
      .def("link", [](PyNetwork& n, const std::string& from, const std::string& to, bool both) {
        auto a = splitPath(from), b = splitPath(to);
        if (!a || !b) raise(errors().network, "a link joins two PROCESSOR.PROPERTY paths, got '" + from + "' and '" + to + "'");
        n.network->addLink({{a->first, a->second}, {b->first, b->second}, both});
      }, py::arg("from_property"), py::arg("to_property"), py::arg("both") = false,
         "Links two properties of one type: from's value is copied to to (and back with both=True)")
      .def_property_readonly("connections", [](const PyNetwork& n) {
        std::vector<std::pair<std::string, std::string>> out;
        for (auto& c : n.network->connections()) out.emplace_back(c.from->path(), c.to->path());
        return out;
      })
      .def_property_readonly("processors", [](const PyNetwork& n) {
        std::vector<std::string> out;
        for (auto& p : n.network->processors()) out.push_back(p->id());
        return out;
      }, "The processors' ids")
      .def("__getitem__", [](std::shared_ptr<PyNetwork> n, const std::string& id) {
        if (!n->network->find(id))
          throw py::key_error("no processor '" + id + "' (the network has: " + idList(*n->network) + ")");
        return ProcessorHandle{n, id};
      })
      .def("__contains__", [](const PyNetwork& n, const std::string& id) { return n.network->find(id) != nullptr; })
      .def("__len__", [](const PyNetwork& n) { return n.network->processors().size(); })
      .def("evaluate", [](PyNetwork& n) { return ids(evaluate(n)); },
           "Runs what the sinks need and changed; returns the ids that ran")
      .def("render", &render, py::arg("canvas"), py::arg("size") = py::none(), py::arg("float_color") = false,
           R"(Evaluates and returns the canvas's Image. size=(width, height) sets the canvas's size first;
float_color=True makes .color float32 premultiplied instead of uint8 straight alpha.)")
      .def("save", [](PyNetwork& n, const std::filesystem::path& path) {
        try {
          saveWorkspace(*n.network, n.session->registry, path, n.animation ? &*n.animation : nullptr);  // atomic
        } catch (const std::runtime_error& e) {
          raise(errors().workspace, e.what());
        }
        n.path = path;
      }, py::arg("path"), "Writes the workspace atomically (file paths relative to it)")
      .def("to_json", [](const PyNetwork& n) {
        return workspaceToText(*n.network, n.session->registry, {}, n.animation ? &*n.animation : nullptr);
      }, "The workspace as JSON text")
      .def_property("animation", &animationOf, &setAnimation,
                    R"(The workspace's "animation" section as a dict ({"duration", "fps", "tracks": [{"target",
"keys": [{"time", "value", "interpolation", "easing"}]}], "time"}), or None. Assigning checks it against
the network (WorkspaceError naming every problem); None removes it. See docs/animation.md.)")
      .def_property_readonly("frame_count", [](const PyNetwork& n) { return n.animation ? n.animation->clock.frameCount() : 0; },
                             "How many frames the animation has (0 without one)")
      .def("render_frame", &renderFrame, py::arg("frame"), py::arg("canvas"), py::arg("size") = py::none(),
           py::arg("float_color") = false,
           "Sets the network to the animation's frame and renders the canvas (the picture `voxflow animate` writes)");

  m.def("load", [session](const std::filesystem::path& path) { return load(session, path); }, py::arg("path"),
        "Loads a workspace file; every problem it has raises WorkspaceError (all of them in one message)");
  m.def("loads", [session](const std::string& text) {
    auto loaded = workspaceFromText(text, session->registry);
    if (!loaded.ok()) {
      std::string msg = "the workspace text does not load:";
      for (const auto& p : loaded.problems) msg += "\n  " + p.toString();
      raise(errors().workspace, msg);
    }
    auto net = std::make_shared<PyNetwork>(session);
    net->network = std::move(loaded.network);
    net->animation = std::move(loaded.animation);
    return net;
  }, py::arg("text"), "Loads a workspace from JSON text");
}

}  // namespace voxflow::python
