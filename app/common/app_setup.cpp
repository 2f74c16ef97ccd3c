#include "common/app_setup.h"

#include <cstdlib>
#include <stdexcept>

#include "standard_modules.h"
#include "voxflow/composite/composite_file.h"
#ifdef VOXFLOW_WITH_PYTHON
#include "embed/python_embedding.h"
#endif

#ifndef VOXFLOW_INSTALL_LIBDIR
#define VOXFLOW_INSTALL_LIBDIR "lib"
#endif

namespace voxflow {

std::filesystem::path installPrefix() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return exe.parent_path().parent_path();
}

std::vector<PluginSearchEntry> pluginSearchPath() {
  std::vector<PluginSearchEntry> out;
  if (auto prefix = installPrefix(); !prefix.empty())
    out.push_back({prefix / VOXFLOW_INSTALL_LIBDIR / "voxflow" / "plugins", "install", false});
  std::filesystem::path data;
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg && std::filesystem::path(xdg).is_absolute())
    data = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home)
    data = std::filesystem::path(home) / ".local" / "share";
  if (!data.empty()) out.push_back({data / "voxflow" / "plugins", "user", false});
  for (auto& p : PluginLoader::pathFromEnvironment()) out.push_back({p, "VOXFLOW_PLUGIN_PATH", true});
  return out;
}

void setUpApplication(AppSetup& setup, const std::vector<std::filesystem::path>& pluginFiles) {
  registerStandardModules(setup.plugins, setup.modules);
  auto refused = [&](const PluginRecord& r) {
    if (r.state == PluginRecord::State::Refused) setup.warnings.push_back(r.reason + " (from " + r.foundIn + ")");
    for (const auto& c : r.conflicts) setup.warnings.push_back(c);
  };
  // Development mode: the libraries named by --plugin load before the
  // search path, so a fresh build wins over a copy installed earlier in the
  // user or system folder (which is then skipped with a warning naming
  // both), rather than being refused as a second module of that name.
  std::vector<std::filesystem::path> composites;
  for (const auto& file : pluginFiles) {
    if (isCompositeFile(file)) composites.push_back(file);
    else refused(setup.plugins.tryLoad(file, setup.modules, "--plugin"));
  }
  auto explicitCopy = [&](const PluginRecord& r) -> const PluginRecord* {
    if (r.state != PluginRecord::State::Refused || r.name.empty()) return nullptr;
    for (const auto& other : setup.plugins.records())
      if (&other != &r && other.foundIn == "--plugin" && other.state == PluginRecord::State::Loaded &&
          other.name == r.name)
        return &other;
    return nullptr;
  };
  auto report = [&](const PluginRecord& r) {
    if (const PluginRecord* chosen = explicitCopy(r)) {
      setup.warnings.push_back("plugin '" + r.name + "': using " + chosen->file.string() + " (--plugin), not the copy " +
                               r.file.string() + " (from " + r.foundIn + ")");
      return;
    }
    refused(r);
  };
  for (const auto& entry : pluginSearchPath()) {
    std::error_code ec;
    if (std::filesystem::is_directory(entry.path, ec)) {
      const auto before = setup.plugins.records().size();
      setup.plugins.loadDirectory(entry.path, setup.modules, entry.foundIn);
      for (auto i = before; i < setup.plugins.records().size(); ++i) report(setup.plugins.records()[i]);
    } else if (entry.required || std::filesystem::exists(entry.path, ec)) {
      report(setup.plugins.tryLoad(entry.path, setup.modules, entry.foundIn));
    }
  }
  // A composite file is a processor type made without C++, from types the
  // plugins above may bring: registered last.
  for (const auto& file : composites) registerCompositeFile(setup.registry, file);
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
