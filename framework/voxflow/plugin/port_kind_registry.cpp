#include "voxflow/plugin/port_kind_registry.h"

#include <algorithm>
#include <stdexcept>

namespace voxflow {

void PortKindRegistry::add(PortKind kind) {
  if (const PortKind* existing = find(kind.name)) {
    if (existing->cxxType == kind.cxxType && existing->size == kind.size) {
      // The same type again: a port met it first, the module's own
      // addPortKind may bring its description.
      if (existing->description.empty() && !kind.description.empty()) {
        auto it = std::find_if(kinds_.begin(), kinds_.end(), [&](const PortKind& k) { return k.name == kind.name; });
        it->description = std::move(kind.description);
      }
      return;
    }
    throw std::runtime_error("port data type '" + kind.name + "' of module '" + kind.module +
                             "' is already registered by module '" + existing->module +
                             "' for another C++ type (" + existing->cxxType + ", " + std::to_string(existing->size) +
                             " bytes; this one " + kind.cxxType + ", " + std::to_string(kind.size) +
                             " bytes): rename one of them, or use the other module's type");
  }
  kinds_.push_back(std::move(kind));
}

const PortKind* PortKindRegistry::find(std::string_view name) const {
  auto it = std::find_if(kinds_.begin(), kinds_.end(), [&](const PortKind& k) { return k.name == name; });
  return it == kinds_.end() ? nullptr : &*it;
}

void PortKindRegistry::removeModule(std::string_view module) {
  std::erase_if(kinds_, [&](const PortKind& k) { return k.module == module; });
}

}  // namespace voxflow
