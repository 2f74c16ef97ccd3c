// voxflow.Network (also what voxflow.load returns) and the processor handles
// it gives out: building, wiring, properties, evaluation and rendering.
#include <algorithm>
#include <unordered_set>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "base/canvas/canvas.h"
#include "core/data_arrays.h"
#include "core/json_python.h"
#include "core/property_values.h"
#include "core/python_arguments.h"
#include "core/python_processor.h"
#include "core/volume_input.h"
#include "module/bindings.h"
#include "module/handle_help.h"
#include "module/suggestions.h"
#include "voxflow/data/image_size_limit.h"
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
  std::vector<std::string> ids;
  for (auto* q : p.properties()) {
    known += (known.empty() ? "" : ", ") + q->id();
    ids.push_back(q->id());
  }
  const std::string msg = p.info().type + " '" + p.id() + "' has no property '" + name + "'" + didYouMean(name, ids) +
                          " (it has: " + (known.empty() ? "none" : known) + ")";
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

// The processors `target` reads from, producers first, `target` last (as
// Evaluator::order, from one processor instead of the sinks).
std::vector<Processor*> upstreamOf(Processor& target) {
  std::vector<Processor*> order;
  std::unordered_set<const Processor*> visited;
  std::vector<std::pair<Processor*, bool>> stack{{&target, false}};
  while (!stack.empty()) {
    const auto [p, producersDone] = stack.back();
    stack.pop_back();
    if (producersDone) {
      order.push_back(p);
      continue;
    }
    if (!visited.insert(p).second) continue;
    stack.emplace_back(p, true);
    for (auto in = p->inports().rbegin(); in != p->inports().rend(); ++in)
      for (auto out = (*in)->connections().rbegin(); out != (*in)->connections().rend(); ++out)
        stack.emplace_back((*out)->owner(), false);
  }
  return order;
}

// Brings `target` up to date. A processor some sink needs is evaluated with
// the whole network (the sinks' render sizes reach it); one no sink needs
// (a lone VolumeSource, whose output Python wants) runs with its upstream,
// as does any with `upstreamOnly` (what checking the time needs: the steps a
// series has, not a picture).
void pull(PyNetwork& n, Processor& target, bool upstreamOnly = false) {
  const auto order = Evaluator(*n.network).order();
  const bool underSink = !upstreamOnly && std::find(order.begin(), order.end(), &target) != order.end();
  py::gil_scoped_release release;  // Python processors take it back while they run
  try {
    n.session->withContext(true, [&](EvaluationContext& ctx) {
      if (underSink) {
        Evaluator(*n.network).evaluate(ctx);
        return;
      }
      for (Processor* p : upstreamOf(target)) {
        p->updateDerived();
        if (p->needsRun()) p->run(ctx);
      }
    });
  } catch (const gl::Unavailable& e) {
    py::gil_scoped_acquire gil;
    raise(errors().render, e.what());
  }
}

// Why `target` has nothing on `port` after a pull: its status and that of
// every processor upstream that is not ready.
std::string whyNoOutput(Processor& target, const std::string& port) {
  std::string s = target.id() + "." + port + " has no data: " + target.info().type + " '" + target.id() + "': " +
                  target.status().toString();
  for (Processor* p : upstreamOf(target))
    if (p != &target && !p->status().isReady()) s += "\n  " + p->id() + " (" + p->info().type + "): " + p->status().toString();
  return s;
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

PyImage render(PyNetwork& n, const std::string& canvasId, py::handle sizeObj, bool floatColor) {
  std::optional<std::pair<int, int>> size;
  if (!sizeObj.is_none()) size = imageSizeArgument(sizeObj, kMaxImageSide);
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
  if (size) canvas->setSize({size->first, size->second});
  try {
    evaluate(n);
  } catch (const gl::Unavailable& e) {
    raise(errors().render, e.what());
  }
  auto image = canvas->image();
  if (!image) raise(errors().render, explainFailure(*n.network, *canvas));
  return PyImage{image, floatColor};
}

// Refuses a time step outside the steps there are. A time target knows them
// when its processor has run on its current data (its slider range:
// VolumeSource, TimeStepSelector), so that processor and what it reads are
// brought up to date first (nothing runs when nothing changed).
void checkTime(PyNetwork& n, long long step) {
  const auto targets = n.network->timeProperties();
  if (targets.empty()) return;  // setTime says why
  for (Property* t : targets) {
    // The top-level processor that has it (its own, or a composite's that exposes it).
    for (auto& p : n.network->processors()) {
      const auto& props = p->properties();
      if (std::find(props.begin(), props.end(), t) == props.end()) continue;
      try {
        pull(n, *p, true);
      } catch (const std::exception&) {
        // It cannot run now (no GL, a file that does not read): the range
        // it has is all there is to check against.
      }
      break;
    }
  }
  for (Property* t : targets) {
    auto* ip = dynamic_cast<IntProperty*>(t);
    if (!ip) continue;
    const long long lo = ip->sliderMin(), hi = ip->sliderMax();
    if (step < lo || step > hi) {
      const std::string where = propertyPath(*ip);
      const std::string msg = ip->hasDataRange()
          ? "time " + std::to_string(step) + " is not a step of the series: " + where + " has " +
                std::to_string(hi - lo + 1) + " steps (" + std::to_string(lo) + ".." + std::to_string(hi) + ")"
          : "time " + std::to_string(step) + " is outside " + where + "'s range " + std::to_string(lo) + ".." +
                std::to_string(hi);
      raise(errors().property, msg);
    }
  }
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

PyImage renderFrame(PyNetwork& n, int frame, const std::string& canvasId, py::handle size, bool floatColor) {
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
  session->track(net);
  return net;
}

// Refuses a port path that names nothing, with the nearest names: the
// processor ids, or that processor's ports of the right direction.
void checkPortPath(const Network& net, const std::string& path, bool outport) {
  const char* kind = outport ? "outport" : "inport";
  if (outport ? net.findOutport(path) != nullptr : net.findInport(path) != nullptr) return;
  const auto parts = splitPath(path);
  if (!parts) raise(errors().network, std::string("a ") + kind + " is PROCESSOR.PORT, got '" + path + "'");
  Processor* p = net.find(parts->first);
  if (!p) {
    std::vector<std::string> ids;
    for (auto& q : net.processors()) ids.push_back(q->id());
    raise(errors().network, "no processor '" + parts->first + "' for " + kind + " '" + path + "'" +
                                didYouMean(parts->first, ids) + " (the network has: " + idList(net) + ")");
  }
  std::vector<std::string> names;
  if (outport)
    for (auto* o : p->outports()) names.push_back(o->name());
  else
    for (auto* i : p->inports()) names.push_back(i->name());
  std::string list;
  for (auto& x : names) list += (list.empty() ? "" : ", ") + x;
  raise(errors().network, p->info().type + " '" + p->id() + "' has no " + kind + " '" + parts->second + "'" +
                              didYouMean(parts->second, names) + " (its " + kind + "s: " + (list.empty() ? "none" : list) +
                              ")");
}

// A property's value; a camera or transfer function comes bound to the
// property, so that changing it in place (rc.camera.eye = ...) sets it.
py::object boundValue(const ProcessorHandle& h, const std::string& name, bool attribute) {
  Property& property = propertyOf(h, name, attribute);
  py::object value = propertyValue(property);
  if (py::hasattr(value, "_bind")) {
    value.attr("_bind")(py::cpp_function([h, name](py::handle v) { setPropertyValue(propertyOf(h, name, true), v); }),
                        propertyPath(property));
  }
  return value;
}

py::dict describeHandle(const ProcessorHandle& h) {
  Processor& p = h.get();
  py::dict d;
  d["id"] = p.id();
  d["type"] = p.info().type;
  py::list props;
  for (auto* q : p.properties()) props.append(fromJson(q->describe(), holdsFloat32(*q)));
  d["properties"] = props;
  return d;
}

}  // namespace

void bindNetwork(py::module_& m, const std::shared_ptr<Session>& session) {
  py::object unset = m.attr("_UNSET");  // spacing left out (bind_data.cpp)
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
        Processor& p = h.get();
        Outport* out = p.outport(port);
        if (!out) {
          std::vector<std::string> names;
          for (auto* o : p.outports()) names.push_back(o->name());
          std::string list;
          for (auto& x : names) list += (list.empty() ? "" : ", ") + x;
          throw py::key_error(p.info().type + " '" + h.id + "' has no outport '" + port + "'" + didYouMean(port, names) +
                              " (its outports: " + (list.empty() ? "none" : list) + ")");
        }
        pull(*h.net, p);
        py::object data = outputOf(*out);
        if (data.is_none() || !p.status().isReady()) raise(errors().voxflow, whyNoOutput(p, port));
        return data;
      }, py::arg("port"), R"(The data on an outport (Image, Volume or VolumeSequence), brought up to date first:
what it depends on is evaluated (only what changed). Raises VoxflowError saying why when the processor
cannot produce it (not ready, an error upstream).)")
      .def("set_volume", [unset](const ProcessorHandle& h, py::handle data, py::handle spacing,
                                 py::handle modelToWorld, py::handle times, py::handle origin, py::handle direction) {
        auto* input = dynamic_cast<VolumeInput*>(&h.get());
        if (!input) throw py::type_error("set_volume needs a VolumeInput, '" + h.id + "' is a " + h.get().info().type);
        const Placement placement = placementFrom(spacing, modelToWorld, origin, direction, unset);
        const bool placed = placement.spacing || placement.modelToWorld || placement.origin || placement.direction;
        auto single = [](std::shared_ptr<const Volume> v) {
          return std::make_shared<VolumeSequence>(std::vector<std::shared_ptr<const Volume>>{std::move(v)},
                                                  std::vector<double>{0.0});
        };
        if (py::isinstance<PySequence>(data) || py::isinstance<PyVolume>(data)) {
          // These carry their own placement: another one given here would be ignored, so it is refused.
          if (placed || !times.is_none())
            throw py::value_error("set_volume: a voxflow." + pythonTypeName(data) +
                                  " is placed already; spacing, model_to_world, origin, direction and times are for "
                                  "arrays (make the Volume with them instead)");
          input->setSequence(py::isinstance<PySequence>(data) ? data.cast<const PySequence&>().sequence
                                                              : single(data.cast<const PyVolume&>().volume));
        } else if (py::isinstance<py::list>(data) || py::isinstance<py::tuple>(data)) {
          input->setSequence(sequenceFrom(data, placement, times));
        } else {
          input->setSequence(single(volumeFromArray(data, placement)));
        }
      }, py::arg("data"), py::arg_v("spacing", unset, "(from model_to_world, else 1 mm)"),
         py::arg("model_to_world") = py::none(), py::arg("times") = py::none(), py::arg("origin") = py::none(),
         py::arg("direction") = py::none(),
         "Gives a VolumeInput its data: a Volume, a VolumeSequence, a 3-D array or a list of them (a time series); "
         "arrays are placed by spacing, model_to_world or origin/direction as for voxflow.Volume")
      .def("__getitem__", [](const ProcessorHandle& h, const std::string& name) { return boundValue(h, name, false); })
      .def("__setitem__", [](const ProcessorHandle& h, const std::string& name, py::handle v) {
        setPropertyValue(propertyOf(h, name, false), v);
      })
      .def("__getattr__", [](const ProcessorHandle& h, const std::string& name) { return boundValue(h, name, true); })
      .def("__setattr__", [](const ProcessorHandle& h, const std::string& name, py::handle v) {
        setPropertyValue(propertyOf(h, name, true), v);
      })
      .def("__dir__", [](const ProcessorHandle& h) {
        std::vector<std::string> out{"id", "type", "properties", "inports", "outports", "status", "error",
                                     "run_count", "instance", "describe", "reset", "output", "set_volume",
                                     "inner", "missing"};
        for (auto* q : h.get().properties()) out.push_back(q->id());
        return out;
      })
      .def("_help", [](const ProcessorHandle& h) { return handleHelp(h.get()); },
           "The text help() shows for this processor: its ports and properties")
      .def("__repr__", [](const ProcessorHandle& h) {
        Processor* p = h.net->network->find(h.id);
        if (!p) return "<voxflow processor '" + h.id + "' (removed)>";
        return "<voxflow processor '" + h.id + "' (" + p->info().type + "), " + p->status().toString() + ">";
      });

  py::class_<PyNetwork, std::shared_ptr<PyNetwork>>(m, "Network", R"(A network of processors (a workspace).

Build one (Network(), add, connect) or load one (voxflow.load). Refused
changes raise NetworkError with the network's message.)")
      .def(py::init([session] {
        auto net = std::make_shared<PyNetwork>(session);
        session->track(net);
        return net;
      }))
      .def_property_readonly("path", [](const PyNetwork& n) -> std::optional<std::string> {
        if (n.path.empty()) return std::nullopt;
        return n.path.string();
      }, "The workspace file it was loaded from or last saved to, or None")
      .def("add", [](std::shared_ptr<PyNetwork> n, const std::string& type, const std::string& id) {
        auto proc = n->session->registry.create(type);
        if (!proc) {
          std::string known;
          std::vector<std::string> types;
          for (auto* e : n->session->registry.all()) {
            known += (known.empty() ? "" : ", ") + e->info->type;
            types.push_back(e->info->type);
          }
          raise(errors().network, "unknown processor type '" + type + "'" + didYouMean(type, types) + " (known: " + known + ")");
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
          [](PyNetwork& n, py::handle stepObj) {
            const long long step = integerArgument(stepObj, "time (a step index)");
            checkTime(n, step);
            n.session->withContext(false, [&](EvaluationContext&) { n.network->setTime(static_cast<int>(step)); });
          },
          "The network's time step: what the editor's slider moves (every time target is set); None when "
          "nothing drives time. A step beyond the steps the series has is refused (PropertyError).")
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
      .def("connect", [](PyNetwork& n, const std::string& from, const std::string& to) {
        checkPortPath(*n.network, from, true);
        checkPortPath(*n.network, to, false);
        n.network->connect(from, to);
      },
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
        if (!n->network->find(id)) {
          std::vector<std::string> ids;
          for (auto& p : n->network->processors()) ids.push_back(p->id());
          throw py::key_error("no processor '" + id + "'" + didYouMean(id, ids) + " (the network has: " +
                              idList(*n->network) + ")");
        }
        return ProcessorHandle{n, id};
      })
      .def("__contains__", [](const PyNetwork& n, const std::string& id) { return n.network->find(id) != nullptr; })
      .def("__len__", [](const PyNetwork& n) { return n.network->processors().size(); })
      .def("evaluate", [](PyNetwork& n) {
        const bool hasSink = std::any_of(n.network->processors().begin(), n.network->processors().end(),
                                         [](const auto& p) { return p->isSink(); });
        if (!hasSink && !n.network->processors().empty() &&
            PyErr_WarnEx(errors().warning.ptr(),
                         "the network has no sink (Canvas, writer): evaluate() runs what sinks need, so nothing "
                         "runs; handle.output(port) runs what that port needs",
                         1) < 0)
          throw py::error_already_set();
        return ids(evaluate(n));
      }, "Runs what the sinks (canvases, writers) need and what changed; returns the ids that ran. Without a "
         "sink nothing runs (a VoxflowWarning says so): output(port) brings one port up to date.")
      .def("__repr__", [](const PyNetwork& n) {
        const auto count = n.network->processors().size();
        std::string s = "<voxflow.Network of " + std::to_string(count) + (count == 1 ? " processor" : " processors");
        if (count) s += ": " + idList(*n.network);
        if (!n.path.empty()) s += " (" + n.path.string() + ")";
        return s + ">";
      })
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
    session->track(net);
    return net;
  }, py::arg("text"), "Loads a workspace from JSON text");
}

}  // namespace voxflow::python
