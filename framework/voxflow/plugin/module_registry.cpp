#include "voxflow/plugin/module_registry.h"

#include <algorithm>
#include <stdexcept>

#include "voxflow/graph/processor.h"

namespace voxflow {

void ModuleRegistry::beginModule(RegisteredModule module) {
  if (registering_) throw std::logic_error("ModuleRegistry::beginModule: a module is already being registered");
  if (const auto* existing = findModule(module.name))
    throw std::runtime_error("a module named '" + module.name + "' is already loaded" +
                             (existing->file.empty() ? std::string(" (built in)")
                                                     : " from '" + existing->file.string() + "'"));
  for (const auto& needed : module.requiredModules)
    if (!findModule(needed))
      throw std::runtime_error("module '" + module.name + "' needs module '" + needed +
                               "', which is not loaded (load the plugin that provides it first)");
  processors_.setOrigin(module.name, module.file, module.builtIn);
  processors_.setModuleVersion(module.name, module.version);
  modules_.push_back(std::move(module));
  registering_ = true;
}

void ModuleRegistry::endModule() {
  registering_ = false;
  processors_.setOrigin("", {});
}

void ModuleRegistry::abandonModule() {
  if (!registering_) return;
  const std::string name = modules_.back().name;
  processors_.removeOrigin(name);
  volumeReaders_.removeOrigin(name);
  portKinds_.removeModule(name);
  widgets_.removeModule(name);
  modules_.pop_back();
  endModule();
}

void ModuleRegistry::addPortKindsOf(const Processor& processor) {
  auto add = [&](const Port& port) {
    if (const std::type_info* type = port.dataTypeInfo())
      portKinds_.add(PortKind{std::string(port.dataType()), type->name(), port.dataTypeSize(), {}, current()});
  };
  for (const Inport* in : processor.inports()) add(*in);
  for (const Outport* out : processor.outports()) add(*out);
}

const RegisteredModule* ModuleRegistry::findModule(std::string_view name) const {
  auto it = std::find_if(modules_.begin(), modules_.end(), [&](const RegisteredModule& m) { return m.name == name; });
  return it == modules_.end() ? nullptr : &*it;
}

}  // namespace voxflow
