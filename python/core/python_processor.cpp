#include "core/python_processor.h"

#include <set>
#include <sstream>

#include "voxflow/graph/network.h"

#include "core/data_arrays.h"
#include "core/json_python.h"
#include "core/python_time_limit.h"
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/ports/volume_sequence_port.h"
#include "voxflow/properties/string_property.h"
#include "voxflow/properties/transfer_function_property.h"

namespace py = pybind11;

namespace voxflow::python {
namespace {

// What a Python processor's process() may take when its class says nothing.
constexpr double kDefaultTimeLimitSeconds = 60.0;

std::string str(py::handle h) { return py::str(h); }
std::string formatSeconds(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}
std::string typeName(py::handle h) { return str(py::type::of(h).attr("__name__")); }

std::string attrString(py::handle cls, const char* name, std::string fallback) {
  if (!py::hasattr(cls, name)) return fallback;
  py::object v = cls.attr(name);
  return v.is_none() ? fallback : str(v);
}

// Declarations are small objects with spec() (voxflow/processor.py) or dicts.
nlohmann::json specOf(py::handle decl) {
  return toJson(py::hasattr(decl, "spec") ? decl.attr("spec")() : py::reinterpret_borrow<py::object>(decl));
}

std::vector<PortSpec> portSpecs(py::handle cls, const char* attr, const std::string& type) {
  std::vector<PortSpec> out;
  if (!py::hasattr(cls, attr)) return out;
  std::set<std::string> names;
  for (auto decl : cls.attr(attr)) {
    nlohmann::json j = specOf(decl);
    PortSpec p;
    p.name = j.value("name", "");
    p.dataType = j.value("type", "");
    p.description = j.value("description", "");
    p.optional = j.value("optional", false);
    p.multi = j.value("multi", false);
    if (p.name.empty()) throw py::value_error(type + "." + attr + ": a port needs a name");
    if (p.dataType != "Image" && p.dataType != "Volume" && p.dataType != "VolumeSequence")
      throw py::value_error(type + " port '" + p.name + "': type '" + p.dataType +
                            "' is not a data type (use Image, Volume or VolumeSequence)");
    if (!names.insert(p.name).second) throw py::value_error(type + ": two " + attr + " are named '" + p.name + "'");
    out.push_back(std::move(p));
  }
  return out;
}

template <class P, class V>
std::unique_ptr<Property> parsedDefault(const std::string& id, const std::string& name, const nlohmann::json& def) {
  // Let the property type parse its own default (presets, "#rrggbb", ...).
  P probe(id, name, V{});
  if (!def.is_null())
    if (auto err = probe.fromJson(def)) throw py::value_error("property '" + id + "': default " + *err);
  return std::make_unique<P>(id, name, probe.get());
}

template <class T>
std::unique_ptr<Property> numeric(const std::string& id, const std::string& name, const nlohmann::json& s) {
  if (!s.contains("default") || !s.contains("min") || !s.contains("max"))
    throw py::value_error("property '" + id + "': needs default, min and max");
  try {
    auto p = std::make_unique<NumericProperty<T>>(id, name, s["min"].get<T>(), s["min"].get<T>(), s["max"].get<T>());
    if (auto err = p->fromJson(s["default"])) throw py::value_error("property '" + id + "': default " + *err);
    return std::make_unique<NumericProperty<T>>(id, name, p->get(), p->minValue(), p->maxValue());
  } catch (const nlohmann::json::exception&) {
    throw py::value_error("property '" + id + "': default, min and max must be numbers of the property's shape");
  }
}

// The class's `time_limit`: seconds (a number > 0) or None for no limit.
std::optional<std::chrono::duration<double>> timeLimitOf(py::handle cls, const std::string& type) {
  if (!py::hasattr(cls, "time_limit")) return std::chrono::duration<double>(kDefaultTimeLimitSeconds);
  py::object v = cls.attr("time_limit");
  if (v.is_none()) return std::nullopt;
  if (!py::isinstance<py::int_>(v) && !py::isinstance<py::float_>(v))
    throw py::type_error(type + ".time_limit must be seconds (a number > 0) or None, got a " + typeName(v));
  const double seconds = v.cast<double>();
  if (!(seconds > 0) || seconds > 1e9)
    throw py::value_error(type + ".time_limit must be seconds between 0 and 1e9, or None for no limit; got " + str(v));
  return std::chrono::duration<double>(seconds);
}

}  // namespace

std::unique_ptr<Property> makeProperty(const nlohmann::json& s) {
  const std::string kind = s.value("kind", ""), id = s.value("id", "");
  const std::string name = s.value("name", id);
  const nlohmann::json def = s.value("default", nlohmann::json());
  if (id.empty()) throw py::value_error("a property needs an id");
  std::unique_ptr<Property> p;
  if (kind == "bool") p = std::make_unique<BoolProperty>(id, name, def.is_boolean() && def.get<bool>());
  else if (kind == "int") p = numeric<int>(id, name, s);
  else if (kind == "float") p = numeric<float>(id, name, s);
  else if (kind == "ivec2") p = numeric<glm::ivec2>(id, name, s);
  else if (kind == "ivec3") p = numeric<glm::ivec3>(id, name, s);
  else if (kind == "vec2") p = numeric<glm::vec2>(id, name, s);
  else if (kind == "vec3") p = numeric<glm::vec3>(id, name, s);
  else if (kind == "vec4") p = numeric<glm::vec4>(id, name, s);
  else if (kind == "color") p = parsedDefault<ColorProperty, glm::vec4>(id, name, def);
  else if (kind == "string") p = std::make_unique<StringProperty>(id, name, def.is_string() ? def.get<std::string>() : "");
  else if (kind == "camera") p = parsedDefault<CameraProperty, Camera>(id, name, def);
  else if (kind == "transfer_function") p = parsedDefault<TransferFunctionProperty, TransferFunction>(id, name, def);
  else if (kind == "option") {
    std::vector<Option> options;
    for (const auto& o : s.value("options", nlohmann::json::array())) {
      if (o.is_string()) options.push_back({o.get<std::string>(), o.get<std::string>()});
      else if (o.is_array() && o.size() == 2) options.push_back({o[0].get<std::string>(), o[1].get<std::string>()});
    }
    if (options.empty()) throw py::value_error("option property '" + id + "' needs options");
    const std::string d = def.is_string() ? def.get<std::string>() : options.front().id;
    bool known = false;
    for (auto& o : options) known = known || o.id == d;
    if (!known) throw py::value_error("option property '" + id + "': default '" + d + "' is not one of its options");
    p = std::make_unique<OptionProperty>(id, name, std::move(options), d);
  } else {
    throw py::value_error("property '" + id + "': unknown kind '" + kind +
                          "' (bool, int, float, ivec2, ivec3, vec2, vec3, vec4, color, string, option, camera, "
                          "transfer_function)");
  }
  if (s.contains("description") && s["description"].is_string()) p->setDescription(s["description"].get<std::string>());
  if (s.contains("unit") && s["unit"].is_string()) p->setUnit(s["unit"].get<std::string>());
  return p;
}

std::shared_ptr<PythonProcessorType> PythonProcessorType::fromClass(py::handle cls) {
  if (!py::isinstance<py::type>(cls)) throw py::type_error("voxflow.register expects a class, got " + typeName(cls));
  if (!py::hasattr(cls, "process")) throw py::type_error(str(cls.attr("__name__")) + " has no process() method");
  std::shared_ptr<PythonProcessorType> t(new PythonProcessorType());
  t->cls_ = py::reinterpret_borrow<py::object>(cls);
  auto& info = t->info_;
  info.type = attrString(cls, "type", str(cls.attr("__name__")));
  info.displayName = attrString(cls, "display_name", info.type);
  info.category = attrString(cls, "category", "Python");
  std::string doc = attrString(cls, "__doc__", "");
  info.description = attrString(cls, "description", doc.substr(0, doc.find("\n\n")));
  info.isSink = py::hasattr(cls, "sink") && cls.attr("sink").cast<bool>();
  t->timeLimit_ = timeLimitOf(cls, info.type);
  t->inports_ = portSpecs(cls, "inports", info.type);
  t->outports_ = portSpecs(cls, "outports", info.type);
  std::set<std::string> ids;
  if (py::hasattr(cls, "properties")) {
    for (auto decl : cls.attr("properties")) {
      nlohmann::json spec = specOf(decl);
      makeProperty(spec);  // refuse a bad declaration now, not at the first add()
      if (!ids.insert(spec.value("id", "")).second)
        throw py::value_error(info.type + ": two properties have the id '" + spec.value("id", "") + "'");
      t->properties_.push_back(std::move(spec));
    }
  }
  return t;
}

PythonProcessorType::~PythonProcessorType() {
  if (!Py_IsInitialized()) {
    cls_.release();  // the interpreter is gone; nothing left to free
    return;
  }
  py::gil_scoped_acquire gil;
  cls_ = py::object();
}

void PythonProcessorType::registerInto(const std::shared_ptr<PythonProcessorType>& type,
                                       ProcessorRegistry& registry) {
  // The first registration of a type wins (ProcessorRegistry::add): a second
  // class of the same name is refused here, in Python, with the reason.
  if (!registry.add(type->info(), [type] { return std::make_unique<PythonProcessor>(type); }))
    throw NetworkError("a processor type '" + type->info().type + "' is already registered");
}

PythonProcessor::PythonProcessor(std::shared_ptr<const PythonProcessorType> type)
    : Processor(type->info()), type_(std::move(type)) {
  auto makeIn = [](const PortSpec& s) -> std::unique_ptr<Inport> {
    const auto kind = s.multi ? Inport::Kind::Multi : Inport::Kind::Single;
    if (s.dataType == "Image") return std::make_unique<ImageInport>(s.name, s.description, s.optional, kind);
    if (s.dataType == "Volume") return std::make_unique<VolumeInport>(s.name, s.description, s.optional, kind);
    return std::make_unique<VolumeSequenceInport>(s.name, s.description, s.optional, kind);
  };
  auto makeOut = [](const PortSpec& s) -> std::unique_ptr<Outport> {
    if (s.dataType == "Image") return std::make_unique<ImageOutport>(s.name, s.description);
    if (s.dataType == "Volume") return std::make_unique<VolumeOutport>(s.name, s.description);
    return std::make_unique<VolumeSequenceOutport>(s.name, s.description);
  };
  for (const auto& s : type_->inports()) addPort(*ownedInports_.emplace_back(makeIn(s)));
  for (const auto& s : type_->outports()) addPort(*ownedOutports_.emplace_back(makeOut(s)));
  for (const auto& s : type_->properties()) addProperty(*ownedProperties_.emplace_back(makeProperty(s)));

  py::gil_scoped_acquire gil;
  instance_ = type_->pythonClass()();
  // The object reaches its ports and properties through this (it dies with us).
  instance_.attr("_native") = py::cast(this, py::return_value_policy::reference);
}

PythonProcessor::~PythonProcessor() {
  if (!Py_IsInitialized()) {
    instance_.release();
    return;
  }
  py::gil_scoped_acquire gil;
  if (instance_) py::setattr(instance_, "_native", py::none());
  instance_ = py::object();
}

py::object PythonProcessor::input(const std::string& name) const {
  Inport* in = inport(name);
  if (!in) throw py::key_error(info().type + " has no inport '" + name + "'");
  auto wrap = [&](Outport* o) -> py::object {
    if (auto* p = dynamic_cast<ImageOutport*>(o)) return p->data() ? py::cast(PyImage{p->data()}) : py::none();
    if (auto* p = dynamic_cast<VolumeOutport*>(o)) return p->data() ? py::cast(PyVolume{p->data()}) : py::none();
    if (auto* p = dynamic_cast<VolumeSequenceOutport*>(o))
      return p->data() ? py::cast(PySequence{p->data()}) : py::none();
    return py::none();
  };
  if (in->isMulti()) {
    py::list all;
    for (auto* o : in->connections())
      if (py::object v = wrap(o); !v.is_none()) all.append(v);
    return all;
  }
  return in->connections().empty() ? py::none() : wrap(in->connections().front());
}

void PythonProcessor::setOutput(const std::string& name, py::handle value) {
  Outport* out = outport(name);
  if (!out) throw py::key_error(info().type + " has no outport '" + name + "'");
  const std::string what = "outport '" + name + "' (" + std::string(out->dataType()) + ")";
  if (auto* p = dynamic_cast<ImageOutport*>(out)) {
    if (py::isinstance<PyImage>(value)) return p->setData(value.cast<const PyImage&>().image);
    if (py::isinstance<py::array>(value)) return p->setData(imageFromArrays(value, py::none()));
  } else if (auto* p = dynamic_cast<VolumeOutport*>(out)) {
    if (py::isinstance<PyVolume>(value)) return p->setData(value.cast<const PyVolume&>().volume);
    if (py::isinstance<py::array>(value)) return p->setData(volumeFromArray(value));
  } else if (auto* p = dynamic_cast<VolumeSequenceOutport*>(out)) {
    if (py::isinstance<PySequence>(value)) return p->setData(value.cast<const PySequence&>().sequence);
    if (py::isinstance<py::list>(value)) return p->setData(sequenceFrom(value, {}, py::none()));
  }
  throw py::type_error("a " + typeName(value) + " cannot go on " + what + ": give a voxflow." +
                       std::string(out->dataType()) + " or a numpy array");
}

std::string describePythonError(py::error_already_set& e) {
  std::string text = typeName(e.value()) + ": " + str(e.value());
  // Where it was raised: the innermost frame of the traceback.
  py::object tb = e.trace();
  if (tb && !tb.is_none()) {
    while (!tb.attr("tb_next").is_none()) tb = tb.attr("tb_next");
    py::object code = tb.attr("tb_frame").attr("f_code");
    text += " (" + str(code.attr("co_filename")) + " line " + str(tb.attr("tb_lineno")) + ", in " +
            str(code.attr("co_name")) + ")";
  }
  return text;
}

void PythonProcessor::process(EvaluationContext&) {
  py::gil_scoped_acquire gil;
  for (auto& o : ownedOutports_) o->clearData();
  try {
    py::object result;
    {
      PythonTimeLimit limit(type_->timeLimit());
      try {
        result = instance_.attr("process")();
      } catch (py::error_already_set& e) {
        if (!limit.expired() || !e.matches(PyExc_TimeoutError)) throw;
        throw std::runtime_error("process() ran longer than its time limit of " +
                                 formatSeconds(type_->timeLimit()->count()) + " s and was stopped (" +
                                 describePythonError(e) + "); raise " + info().type +
                                 ".time_limit (seconds, or None for no limit) if it needs longer");
      }
    }
    if (py::isinstance<py::dict>(result)) {
      for (auto [k, v] : result.cast<py::dict>()) setOutput(str(k), v);
    } else if (!result.is_none()) {
      if (ownedOutports_.size() != 1)
        throw py::type_error("process() returned a " + typeName(result) +
                             "; with several outports return a dict {port name: data}");
      setOutput(ownedOutports_.front()->name(), result);
    }
  } catch (py::error_already_set& e) {
    throw std::runtime_error(describePythonError(e));
  } catch (const py::builtin_exception& e) {
    throw std::runtime_error(e.what());
  }
  for (auto& o : ownedOutports_)
    if (!o->hasData()) throw std::runtime_error("process() put no data on outport '" + o->name() + "'");
}

}  // namespace voxflow::python
