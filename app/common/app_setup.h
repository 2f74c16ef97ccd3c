#pragma once
// The set of processor types an application session knows: the standard
// processors, then every plugin on VOXFLOW_PLUGIN_PATH, then the plugins
// named on the command line. Owned by main(); destroy networks first.
#include <filesystem>
#include <string>
#include <vector>

#include "voxflow/plugin_loader.h"
#include "voxflow/processor_registry.h"

namespace voxflow {

struct AppSetup {
  ProcessorRegistry registry;
  PluginLoader plugins;
  // Problems loading plugins from VOXFLOW_PLUGIN_PATH (reported, not fatal).
  std::vector<std::string> warnings;
};

// Throws PluginError when a plugin named in `pluginFiles` cannot be loaded.
void setUpApplication(AppSetup& setup, const std::vector<std::filesystem::path>& pluginFiles);

}  // namespace voxflow
