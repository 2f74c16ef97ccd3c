#pragma once
// Registers modules (module.h): the standard ones built into the program,
// and plugin libraries loaded at run time (dlopen), each a module. Libraries stay loaded for the loader's lifetime: processors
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

#include "voxflow/plugin/module.h"
#include "voxflow/plugin/module_registry.h"

namespace voxflow {

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One plugin file the loader saw.
struct PluginRecord {
  enum class State { Loaded, Refused };
  std::filesystem::path file;
  std::string foundIn;  // where it came from: "install", "user", "VOXFLOW_PLUGIN_PATH", "--plugin", ...
  State state = State::Refused;
  std::string reason;                  // why it was refused (the PluginError's message)
  std::string name;                    // the module's name, once its entry was read
  int version = 0;                     // the module's version, once its entry was read
  std::vector<std::string> types;      // the processor types it registered
  std::vector<std::string> readers;    // the volume readers it registered (their names)
  std::vector<std::string> conflicts;  // TypeConflict messages: types it lost to an earlier plugin
};

class PluginLoader {
 public:
  PluginLoader() = default;
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  // Registers a module (a plugin's, or a standard one: builtIn). Throws
  // PluginError on an ABI mismatch (naming both versions), on a module name
  // already loaded, on a required module that is not, and when registration
  // throws anything (a std::exception or not); what it registered before
  // is then removed.
  void registerModule(const ModuleEntry& entry, ModuleRegistry& modules, const std::filesystem::path& file = {},
                      bool builtIn = false);
  // dlopen + entry lookup + registerModule. Throws PluginError saying what
  // and where: file not found, not a shared library, no entry symbol, a
  // plugin of an older ABI (with how to rebuild it), wrong ABI or compiler
  // tag, registration failed. Recorded either way.
  void load(const std::filesystem::path& file, ModuleRegistry& modules, std::string foundIn = "--plugin");
  // load() that never throws: the record says what happened.
  const PluginRecord& tryLoad(const std::filesystem::path& file, ModuleRegistry& modules, std::string foundIn);
  // Loads every *.so in a folder (sorted by name); returns the errors (one
  // per failing file).
  std::vector<std::string> loadDirectory(const std::filesystem::path& dir, ModuleRegistry& modules,
                                         std::string foundIn = "folder");
  // The folders and files named by VOXFLOW_PLUGIN_PATH (':'-separated).
  static std::vector<std::filesystem::path> pathFromEnvironment();

  const std::vector<PluginRecord>& records() const { return records_; }

 private:
  std::vector<PluginRecord> records_;
  std::vector<void*> handles_;
  PluginRecord* current_ = nullptr;  // the record of the file being loaded
};

}  // namespace voxflow
