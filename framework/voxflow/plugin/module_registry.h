#pragma once
// Everything an application knows from its modules: their processor types,
// volume readers, port kinds, editor widgets and workspace migrations, and
// which module brought each. An ordinary object owned by main() (or a test,
// or the Python session), never global; filled by PluginLoader (the
// standard modules first, then plugins) and read by everything that makes
// processors, reads files or draws properties.
//
// A module's registration function (module.h) calls the add* functions
// below; each addition is recorded under the module being registered, so
// `voxflow processors`, `formats` and `plugins` and the editor can say
// where each entry came from, and a module whose registration fails is
// removed again as a whole.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <typeinfo>

#include <nlohmann/json.hpp>

#include "voxflow/graph/data_port.h"
#include "voxflow/io/volume_reader_registry.h"
#include "voxflow/plugin/port_kind_registry.h"
#include "voxflow/plugin/processor_registry.h"
#include "voxflow/plugin/property_widget_registry.h"

namespace voxflow {

struct RegisteredModule {
  std::string name;
  std::string description;
  int version = 1;
  std::vector<std::string> requiredModules;
  std::filesystem::path file;  // the plugin library; empty for modules built into the program
  bool builtIn = false;        // one of the standard modules (processors/<module>/module.cpp)
};

class ModuleRegistry {
 public:
  ProcessorRegistry& processors() { return processors_; }
  const ProcessorRegistry& processors() const { return processors_; }
  VolumeReaderRegistry& volumeReaders() { return volumeReaders_; }
  const VolumeReaderRegistry& volumeReaders() const { return volumeReaders_; }
  const PortKindRegistry& portKinds() const { return portKinds_; }
  const PropertyWidgetRegistry& propertyWidgets() const { return widgets_; }

  // --- What a module's registration function calls ---------------------
  // Also registers the data types of its ports with this module (as
  // addPortKind does), so a port type named like another module's but of
  // another C++ type or size is refused here, naming both modules, instead
  // of connecting to it.
  template <class P>
  void addProcessor() {
    processors_.add<P>();
    addPortKindsOf(P());
  }
  void addVolumeReader(std::unique_ptr<VolumeReader> reader) { volumeReaders_.add(std::move(reader), current()); }
  // A data type that travels through ports (DataTraits<T>::name()). A name
  // another module registered for a different C++ type is refused (throws),
  // naming both modules: two structs named alike must never connect.
  template <class T>
  void addPortKind(std::string description = {}) {
    portKinds_.add(PortKind{std::string(DataTraits<T>::name()), typeid(T).name(), sizeof(T), std::move(description),
                            current()});
  }
  // The editor's widget for a property type the editor does not know
  // (Property::typeName()); see property_widget_registry.h.
  void addPropertyWidget(std::string propertyType, PropertyWidget widget) {
    widgets_.add(std::move(propertyType), std::move(widget), current());
  }
  // Upgrades a workspace saved with version `fromVersion` of this module to
  // fromVersion + 1 (rename a property, split a processor, ...). Run on the
  // whole workspace JSON before anything is built from it, in version order.
  void addMigration(int fromVersion, std::function<void(nlohmann::json&)> upgrade) {
    processors_.addMigration(current(), {fromVersion, std::move(upgrade)});
  }

  // --- For PluginLoader --------------------------------------------------
  // Starts recording under `module` (throws std::runtime_error for a name
  // already registered, or a required module that is not).
  void beginModule(RegisteredModule module);
  void endModule();
  // Forgets the module being registered and all it added (its
  // registration failed half way).
  void abandonModule();

  const std::vector<RegisteredModule>& modules() const { return modules_; }
  const RegisteredModule* findModule(std::string_view name) const;

 private:
  const std::string& current() const { return processors_.origin(); }
  void addPortKindsOf(const Processor& processor);

  ProcessorRegistry processors_;
  VolumeReaderRegistry volumeReaders_;
  PortKindRegistry portKinds_;
  PropertyWidgetRegistry widgets_;
  std::vector<RegisteredModule> modules_;
  bool registering_ = false;
};

}  // namespace voxflow
