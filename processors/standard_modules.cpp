#include "standard_modules.h"

#include <array>

#include "voxflow/plugin/plugin_loader.h"

namespace voxflow {

std::span<const ModuleEntry* const> standardModules() {
  static const std::array<const ModuleEntry*, 7> modules{&baseModule(),       &phantomsModule(), &volumeModule(),
                                                         &perceptionModule(), &geometryModule(), &medicalIoModule(),
                                                         &labelsModule()};
  return modules;  // a table, not state
}

void registerStandardModules(PluginLoader& loader, ModuleRegistry& modules) {
  for (const ModuleEntry* entry : standardModules()) loader.registerModule(*entry, modules, {}, /*builtIn=*/true);
}

}  // namespace voxflow
