#pragma once
// The processor types this program knows: the standard ones and those of
// loaded plugins. An ordinary object owned by the application (no global);
// every registration says where it came from, so a missing type can be
// traced to its plugin.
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
  std::string origin;  // the plugin's name ("standard", "example")
};

class ProcessorRegistry {
 public:
  template <class P>
  void add() {
    add(P::processorInfo, [] { return std::make_unique<P>(); });
  }
  // Throws std::runtime_error when the type is already registered (naming
  // both origins).
  void add(const ProcessorInfo& info, ProcessorFactory factory);

  // Null for an unknown type.
  std::unique_ptr<Processor> create(std::string_view type) const;
  const RegisteredProcessor* find(std::string_view type) const;
  // Sorted by type.
  std::vector<const RegisteredProcessor*> all() const;

  // The origin recorded for what is added from now on (set by the plugin loader).
  void setOrigin(std::string origin) { origin_ = std::move(origin); }
  const std::string& origin() const { return origin_; }

 private:
  std::map<std::string, RegisteredProcessor, std::less<>> entries_;
  std::string origin_ = "standard";
};

}  // namespace voxflow
