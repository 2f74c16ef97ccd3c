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

#include "voxflow/processor.h"

namespace voxflow {

using ProcessorFactory = std::function<std::unique_ptr<Processor>()>;

struct RegisteredProcessor {
  const ProcessorInfo* info;
  ProcessorFactory create;
  std::string origin;          // the plugin's name ("standard", "example")
  std::filesystem::path file;  // the plugin library; empty for the built-in set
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
  // Forgets every type registered from `origin` (a plugin whose registration
  // failed half way); returns how many.
  std::size_t removeOrigin(std::string_view origin);

  // The origin (plugin name and file) recorded for what is added from now
  // on (set by the plugin loader).
  void setOrigin(std::string origin, std::filesystem::path file = {}) {
    origin_ = std::move(origin);
    file_ = std::move(file);
  }
  const std::string& origin() const { return origin_; }
  const std::filesystem::path& originFile() const { return file_; }

  const std::vector<TypeConflict>& conflicts() const { return conflicts_; }

 private:
  std::map<std::string, RegisteredProcessor, std::less<>> entries_;
  std::vector<TypeConflict> conflicts_;
  std::string origin_ = "standard";
  std::filesystem::path file_;
};

}  // namespace voxflow
