#pragma once
// Loads plugin libraries at run time (dlopen) and registers their
// processors. Libraries stay loaded for the loader's lifetime: processors
// created from them hold code and static data of the library. Destroy the
// networks before the loader.
//
// Every file the loader was given is recorded (records()): loaded, or
// refused with the reason, and where it was found. A plugin that registers a
// type another plugin already registered keeps its other types; the clash
// is recorded on its record and in the registry (first wins).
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

// One plugin file the loader saw.
struct PluginRecord {
  enum class State { Loaded, Refused };
  std::filesystem::path file;
  std::string foundIn;  // where it came from: "install", "user", "VOXFLOW_PLUGIN_PATH", "--plugin", ...
  State state = State::Refused;
  std::string reason;                  // why it was refused (the PluginError's message)
  std::string name;                    // the plugin's name, once its entry was read
  std::vector<std::string> types;      // the types it registered
  std::vector<std::string> conflicts;  // TypeConflict messages: types it lost to an earlier plugin
};

class PluginLoader {
 public:
  PluginLoader() = default;
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  // Registers the processors of an entry (a plugin's, or the standard set).
  // Throws PluginError on an ABI mismatch (naming both versions), on a
  // plugin name already loaded, and when registration throws anything (a
  // std::exception or not); what it registered before is then removed.
  void registerEntry(const PluginEntry& entry, ProcessorRegistry& registry, const std::filesystem::path& file = {});
  // dlopen + entry lookup + registerEntry. Throws PluginError saying what
  // and where: file not found, not a shared library, no entry symbol,
  // wrong ABI or compiler tag, registration failed. Recorded either way.
  void load(const std::filesystem::path& file, ProcessorRegistry& registry, std::string foundIn = "--plugin");
  // load() that never throws: the record says what happened.
  const PluginRecord& tryLoad(const std::filesystem::path& file, ProcessorRegistry& registry, std::string foundIn);
  // Loads every *.so in a folder (sorted by name); returns the errors (one
  // per failing file).
  std::vector<std::string> loadDirectory(const std::filesystem::path& dir, ProcessorRegistry& registry,
                                         std::string foundIn = "folder");
  // The folders and files named by VOXFLOW_PLUGIN_PATH (':'-separated).
  static std::vector<std::filesystem::path> pathFromEnvironment();

  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }
  const std::vector<PluginRecord>& records() const { return records_; }

 private:
  std::vector<LoadedPlugin> plugins_;
  std::vector<PluginRecord> records_;
  std::vector<void*> handles_;
  PluginRecord* current_ = nullptr;  // the record of the file being loaded
};

}  // namespace voxflow
