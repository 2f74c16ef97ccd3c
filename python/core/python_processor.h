#pragma once
// Processors written in Python.
//
// A class deriving from voxflow.Processor (voxflow/processor.py) declares its
// ports and properties as class attributes and works in process():
//
//   class Invert(voxflow.Processor):
//       inports = [voxflow.Inport("image", "Image")]
//       outports = [voxflow.Outport("image", "Image")]
//       properties = [voxflow.FloatProperty("gain", "Gain", 1.0, 0.0, 4.0)]
//       def process(self):
//           rgba = self.input("image").color_float
//           return {"image": voxflow.Image(rgba * self.gain)}
//
// PythonProcessorType reads such a class once (voxflow.register(cls)) and
// makes a ProcessorFactory of it; each PythonProcessor holds real C++ ports
// and properties, so the network, the evaluator (run counts, invalidation),
// workspaces, links and the editor treat it like any other processor. The
// type is saved by its name; the CLI and the editor get it back by running
// the same file (--python FILE.py).
//
// process() runs with the GIL taken (evaluation itself releases it), within
// the class's `time_limit` (PythonTimeLimit). A Python
// exception, a wrong type or shape, or an outport left without data becomes
// the processor's error status, naming the processor, the exception and
// where it was raised.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "core/visibility.h"
#include "voxflow/graph/processor.h"
#include "voxflow/plugin/processor_registry.h"

namespace voxflow::python {

struct PortSpec {
  std::string name;
  std::string dataType;  // "Image", "Volume", "VolumeSequence"
  std::string description;
  bool optional = false;
  bool multi = false;
};

class VOXFLOW_PYTHON_LOCAL PythonProcessorType {
 public:
  // Throws pybind11::value_error / type_error saying what is wrong with the class.
  static std::shared_ptr<PythonProcessorType> fromClass(pybind11::handle cls);
  ~PythonProcessorType();

  const ProcessorInfo& info() const { return info_; }
  const std::vector<PortSpec>& inports() const { return inports_; }
  const std::vector<PortSpec>& outports() const { return outports_; }
  const std::vector<nlohmann::json>& properties() const { return properties_; }
  pybind11::handle pythonClass() const { return cls_; }
  // How long one process() may run (the class's `time_limit` in seconds,
  // None for no limit); past it the call gets a TimeoutError.
  std::optional<std::chrono::duration<double>> timeLimit() const { return timeLimit_; }

  // Adds the type to `registry` (throws when the name is taken).
  static void registerInto(const std::shared_ptr<PythonProcessorType>& type, ProcessorRegistry& registry);

 private:
  PythonProcessorType() = default;
  ProcessorInfo info_;
  std::vector<PortSpec> inports_, outports_;
  std::vector<nlohmann::json> properties_;  // {"kind", "id", "name", "default", "min", "max", "options", ...}
  std::optional<std::chrono::duration<double>> timeLimit_;
  pybind11::object cls_;
};

// A property made from its Python declaration; throws pybind11::value_error.
std::unique_ptr<Property> makeProperty(const nlohmann::json& spec);

class VOXFLOW_PYTHON_LOCAL PythonProcessor : public Processor {
 public:
  explicit PythonProcessor(std::shared_ptr<const PythonProcessorType> type);
  ~PythonProcessor() override;

  const PythonProcessorType& type() const { return *type_; }
  // The Python object (an instance of the registered class).
  pybind11::object instance() const { return instance_; }
  // The data on an inport as voxflow.Image / Volume / VolumeSequence, or
  // None; a list of them for a multi inport.
  pybind11::object input(const std::string& name) const;
  // Puts a value on an outport (voxflow data object or numpy array); throws
  // pybind11::type_error / value_error.
  void setOutput(const std::string& name, pybind11::handle value);

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  std::shared_ptr<const PythonProcessorType> type_;
  std::vector<std::unique_ptr<Inport>> ownedInports_;
  std::vector<std::unique_ptr<Outport>> ownedOutports_;
  std::vector<std::unique_ptr<Property>> ownedProperties_;
  pybind11::object instance_;
};

// "ValueError: bad shape (edges.py line 12)": a Python error in one line.
std::string describePythonError(pybind11::error_already_set& e);

}  // namespace voxflow::python
