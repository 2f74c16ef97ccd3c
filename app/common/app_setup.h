#pragma once
// The set of processor types an application session knows: the standard
// processors, then every plugin on VOXFLOW_PLUGIN_PATH, then the plugins
// named on the command line. Owned by main(); destroy networks first.
#include <filesystem>
#include <memory>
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
  // The embedded interpreter once a --python file ran (type-erased so that
  // builds without Python need no Python headers); the registry's Python
  // processor types need it, so it goes last.
  std::shared_ptr<void> python;
};

// Whether this program can run --python files (built with Python).
bool pythonAvailable();
// Runs each file (--python FILE.py) and registers the processor classes it
// registers. Throws std::runtime_error naming the file and the Python error,
// or saying that this program was built without Python.
void loadPythonFiles(AppSetup& setup, const std::vector<std::filesystem::path>& files);

// Throws PluginError when a plugin named in `pluginFiles` cannot be loaded.
void setUpApplication(AppSetup& setup, const std::vector<std::filesystem::path>& pluginFiles);

}  // namespace voxflow
