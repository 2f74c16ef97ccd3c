#pragma once
// The processor types this program knows: the standard ones and those of
// loaded plugins. An ordinary object owned by the application (no global);
// every registration says where it came from (the plugin's name and file),
// so a missing type can be traced to its plugin and `voxflow processors`
// can say which file each type came from.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "voxflow/graph/processor.h"

namespace voxflow {

using ProcessorFactory = std::function<std::unique_ptr<Processor>()>;

struct RegisteredProcessor {
  const ProcessorInfo* info;
  ProcessorFactory create;
  std::string origin;          // the module's name ("volume", "example", "python")
  std::filesystem::path file;  // the plugin library; empty for the built-in set
  bool builtIn = false;        // from a standard module: saved workspaces need not name its module
};

// Upgrades a workspace saved with version `fromVersion` of a module to
// fromVersion + 1 (ModuleRegistry::addMigration).
struct ModuleMigration {
  int fromVersion;
  std::function<void(nlohmann::json&)> upgrade;
};

// A second registration of a type that is already known. The first one
// stays; this records who lost, so the loader can say so.
struct TypeConflict {
  std::string type;
  std::string keptOrigin, keptFile;
  std::string refusedOrigin, refusedFile;
  // "processor type 'X' of plugin 'b' (/p/libb.so) is already registered by
  //  plugin 'a' (/p/liba.so); keeping the first"
  std::string message() const;
};

class ProcessorRegistry {
 public:
  template <class P>
  void add() {
    add(P::processorInfo, [] { return std::make_unique<P>(); });
  }
  // Registers a type. When the type is already registered the first
  // registration wins: this one is recorded in conflicts() and false is
  // returned (never throws, so one clash does not stop a plugin's other types).
  bool add(const ProcessorInfo& info, ProcessorFactory factory);

  // Null for an unknown type. A factory that throws something that is not a
  // std::exception (foreign code) is reported as a std::runtime_error.
  std::unique_ptr<Processor> create(std::string_view type) const;
  const RegisteredProcessor* find(std::string_view type) const;
  // Sorted by type.
  std::vector<const RegisteredProcessor*> all() const;
  // Forgets every type (and the migrations) registered from `origin` (a
  // module whose registration failed half way); returns how many types.
  std::size_t removeOrigin(std::string_view origin);

  // The origin (module name and file) recorded for what is added from now
  // on (set by ModuleRegistry while a module registers).
  void setOrigin(std::string origin, std::filesystem::path file = {}, bool builtIn = false) {
    origin_ = std::move(origin);
    file_ = std::move(file);
    builtIn_ = builtIn;
  }
  const std::string& origin() const { return origin_; }
  const std::filesystem::path& originFile() const { return file_; }

  const std::vector<TypeConflict>& conflicts() const { return conflicts_; }

  // Module versions and their migrations live here, beside the types they
  // describe, so that a workspace is read with this registry alone. A
  // module absent here has version 0 (unknown to this program).
  void setModuleVersion(const std::string& module, int version) { modules_[module].version = version; }
  void addMigration(const std::string& module, ModuleMigration migration) {
    modules_[module].migrations.push_back(std::move(migration));
  }
  struct ModuleVersion {
    int version = 0;
    std::vector<ModuleMigration> migrations;
  };
  // Every module with a version, by name.
  const std::map<std::string, ModuleVersion, std::less<>>& moduleVersions() const { return modules_; }

 private:
  std::map<std::string, RegisteredProcessor, std::less<>> entries_;
  std::vector<TypeConflict> conflicts_;
  std::map<std::string, ModuleVersion, std::less<>> modules_;
  std::string origin_;
  std::filesystem::path file_;
  bool builtIn_ = false;
};

}  // namespace voxflow
