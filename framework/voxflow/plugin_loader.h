#pragma once
// Loads plugin libraries at run time (dlopen) and registers their
// processors. Libraries stay loaded for the loader's lifetime: processors
// created from them hold code and static data of the library. Destroy the
// networks before the loader.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "voxflow/plugin.h"

namespace voxflow {

class ProcessorRegistry;

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoadedPlugin {
  std::string name;
  std::string description;
  std::filesystem::path file;  // empty for the built-in standard processors
};

class PluginLoader {
 public:
  PluginLoader() = default;
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  // Registers the processors of an entry (a plugin's, or the standard set).
  // Throws PluginError on an ABI mismatch, naming both versions.
  void registerEntry(const PluginEntry& entry, ProcessorRegistry& registry, const std::filesystem::path& file = {});
  // dlopen + entry lookup + registerEntry. Throws PluginError saying what
  // and where: file not found, not a shared library, no entry symbol,
  // wrong ABI, a type already registered.
  void load(const std::filesystem::path& file, ProcessorRegistry& registry);
  // Loads every lib*.so in a folder; returns the errors (one per failing file).
  std::vector<std::string> loadDirectory(const std::filesystem::path& dir, ProcessorRegistry& registry);
  // The folders and files named by VOXFLOW_PLUGIN_PATH (':'-separated).
  static std::vector<std::filesystem::path> pathFromEnvironment();

  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }

 private:
  std::vector<LoadedPlugin> plugins_;
  std::vector<void*> handles_;
};

}  // namespace voxflow
