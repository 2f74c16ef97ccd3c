#include "common/app_setup.h"

#include "standard_processors.h"
#include "voxflow/composite_file.h"

namespace voxflow {

void setUpApplication(AppSetup& setup, const std::vector<std::filesystem::path>& pluginFiles) {
  setup.plugins.registerEntry(standardProcessorsEntry(), setup.registry);
  for (const auto& entry : PluginLoader::pathFromEnvironment()) {
    std::error_code ec;
    if (std::filesystem::is_directory(entry, ec)) {
      for (auto& w : setup.plugins.loadDirectory(entry, setup.registry)) setup.warnings.push_back(w);
    } else {
      try {
        setup.plugins.load(entry, setup.registry);
      } catch (const PluginError& e) {
        setup.warnings.push_back(std::string(e.what()) + " (from VOXFLOW_PLUGIN_PATH)");
      }
    }
  }
  for (const auto& file : pluginFiles) {
    // A composite file is a processor type made without C++.
    if (isCompositeFile(file)) registerCompositeFile(setup.registry, file);
    else setup.plugins.load(file, setup.registry);
  }
}

}  // namespace voxflow
