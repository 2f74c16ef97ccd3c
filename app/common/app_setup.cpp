#include "common/app_setup.h"

#include <stdexcept>

#include "standard_processors.h"
#include "voxflow/composite_file.h"
#ifdef VOXFLOW_WITH_PYTHON
#include "embed/python_embedding.h"
#endif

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

bool pythonAvailable() {
#ifdef VOXFLOW_WITH_PYTHON
  return true;
#else
  return false;
#endif
}

void loadPythonFiles(AppSetup& setup, const std::vector<std::filesystem::path>& files) {
  if (files.empty()) return;
#ifdef VOXFLOW_WITH_PYTHON
  if (!setup.python) setup.python = std::make_shared<python::Embedding>();
  auto& embedding = *static_cast<python::Embedding*>(setup.python.get());
  for (const auto& f : files) embedding.runFile(f, setup.registry);
#else
  (void)setup;
  throw std::runtime_error("--python " + files.front().string() +
                           ": this program was built without Python (install python3-dev and pybind11-dev, rebuild)");
#endif
}

}  // namespace voxflow
