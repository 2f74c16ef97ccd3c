#pragma once
// What an application session knows: the standard modules
// (standard_modules.h), then the plugins, in this order (the first
// registration of a type, and of a module name, wins):
//   1. the libraries named by --plugin (development mode: a fresh build
//      wins over an installed copy of the same plugin, which is skipped
//      with a warning naming both files)
//   2. <prefix>/lib/voxflow/plugins       next to the installed program ("install")
//   3. $XDG_DATA_HOME/voxflow/plugins     default ~/.local/share/voxflow/plugins ("user")
//   4. the folders and files of VOXFLOW_PLUGIN_PATH (':'-separated)
//   5. the composite files named by --plugin
// A folder of 2 or 3 that does not exist is skipped silently; anything named
// explicitly (1, 4) that is missing is reported. A plugin that cannot be
// loaded is reported (warnings) and skipped: the session goes on without it.
// Owned by main(); destroy networks first.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/plugin/processor_registry.h"

namespace voxflow {

struct AppSetup {
  // What the modules brought (processors, readers, widgets, migrations).
  ModuleRegistry modules;
  // Its processor types, the part most of the application uses.
  ProcessorRegistry& registry = modules.processors();
  PluginLoader plugins;
  // Refused plugins and type conflicts, one line each, naming the files.
  std::vector<std::string> warnings;
  // The embedded interpreter once a --python file ran (type-erased so that
  // builds without Python need no Python headers); the registry's Python
  // processor types need it, so it goes last.
  std::shared_ptr<void> python;
};

struct PluginSearchEntry {
  std::filesystem::path path;  // a folder, or a single file (VOXFLOW_PLUGIN_PATH may name files)
  std::string foundIn;         // "install", "user", "VOXFLOW_PLUGIN_PATH"
  bool required;               // a missing path is reported
};

// The installation prefix of the running program: the folder above the one
// holding the executable (<prefix>/bin/voxflow).
std::filesystem::path installPrefix();
// Entries 1-3 of the search path above, in order.
std::vector<PluginSearchEntry> pluginSearchPath();

// Whether this program can run --python files (built with Python).
bool pythonAvailable();
// Runs each file (--python FILE.py) and registers the processor classes it
// registers. Throws std::runtime_error naming the file and the Python error,
// or saying that this program was built without Python.
void loadPythonFiles(AppSetup& setup, const std::vector<std::filesystem::path>& files);

// Never throws for a bad plugin; see warnings.
void setUpApplication(AppSetup& setup, const std::vector<std::filesystem::path>& pluginFiles);

}  // namespace voxflow
