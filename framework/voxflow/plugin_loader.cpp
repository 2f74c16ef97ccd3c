#include "voxflow/plugin_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "voxflow/processor_registry.h"

namespace voxflow {

PluginLoader::~PluginLoader() {
  // Deliberately no dlclose: static ProcessorInfo objects of a plugin are
  // referenced by the registry, and unloading C++ code with live objects is
  // undefined. The OS reclaims the mappings at exit.
}

void PluginLoader::registerEntry(const PluginEntry& entry, ProcessorRegistry& registry,
                                 const std::filesystem::path& file) {
  const std::string where = file.empty() ? std::string("built-in plugin") : "plugin '" + file.string() + "'";
  if (entry.abiVersion != kPluginAbiVersion)
    throw PluginError(where + " was built for plugin ABI version " + std::to_string(entry.abiVersion) +
                      ", but this Voxflow has version " + std::to_string(kPluginAbiVersion) +
                      "; rebuild the plugin against this Voxflow");
  if (entry.cxxAbiTag != kCxxAbiTag)
    throw PluginError(where + " was built with C++ ABI " + std::to_string(entry.cxxAbiTag) + ", this Voxflow with " +
                      std::to_string(kCxxAbiTag) + "; rebuild it with the same compiler");
  if (!entry.registerProcessors || !entry.name)
    throw PluginError(where + " has an incomplete entry (no name or no register function)");
  for (const auto& p : plugins_)
    if (p.name == entry.name) throw PluginError(where + ": a plugin named '" + p.name + "' is already loaded" +
                                                (p.file.empty() ? "" : " from '" + p.file.string() + "'"));
  const std::string previous = registry.origin();
  registry.setOrigin(entry.name);
  try {
    entry.registerProcessors(registry);
  } catch (const std::exception& e) {
    registry.setOrigin(previous);
    throw PluginError(where + " failed to register its processors: " + e.what());
  }
  registry.setOrigin(previous);
  plugins_.push_back({entry.name, entry.description ? entry.description : "", file});
}

void PluginLoader::load(const std::filesystem::path& file, ProcessorRegistry& registry) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw PluginError("plugin '" + file.string() + "' does not exist");
  const auto absolute = std::filesystem::absolute(file);
  void* handle = ::dlopen(absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw PluginError("cannot load plugin '" + file.string() + "': " + ::dlerror());
  ::dlerror();
  void* symbol = ::dlsym(handle, kPluginEntrySymbol);
  if (!symbol) {
    ::dlclose(handle);
    throw PluginError("'" + file.string() + "' is not a Voxflow plugin: it exports no '" +
                      std::string(kPluginEntrySymbol) + "' function (define one with VOXFLOW_PLUGIN)");
  }
  using EntryFunction = const PluginEntry* (*)();
  const PluginEntry* entry = reinterpret_cast<EntryFunction>(symbol)();
  if (!entry) {
    ::dlclose(handle);
    throw PluginError("plugin '" + file.string() + "' returned no entry");
  }
  try {
    registerEntry(*entry, registry, absolute);
  } catch (...) {
    // Nothing of it was registered on an ABI mismatch; on a partial
    // registration the registry holds pointers into it, so keep it loaded.
    handles_.push_back(handle);
    throw;
  }
  handles_.push_back(handle);
}

std::vector<std::string> PluginLoader::loadDirectory(const std::filesystem::path& dir, ProcessorRegistry& registry) {
  std::vector<std::string> errors;
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".so") files.push_back(e.path());
  if (ec) errors.push_back("cannot read plugin folder '" + dir.string() + "': " + ec.message());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      load(f, registry);
    } catch (const PluginError& e) {
      errors.push_back(e.what());
    }
  }
  return errors;
}

std::vector<std::filesystem::path> PluginLoader::pathFromEnvironment() {
  std::vector<std::filesystem::path> out;
  const char* env = std::getenv("VOXFLOW_PLUGIN_PATH");
  if (!env) return out;
  std::stringstream s(env);
  std::string item;
  while (std::getline(s, item, ':'))
    if (!item.empty()) out.emplace_back(item);
  return out;
}

}  // namespace voxflow
