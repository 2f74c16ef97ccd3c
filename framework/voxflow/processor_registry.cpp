#include "voxflow/processor_registry.h"

#include <stdexcept>

namespace voxflow {

void ProcessorRegistry::add(const ProcessorInfo& info, ProcessorFactory factory) {
  if (auto* existing = find(info.type))
    throw std::runtime_error("processor type '" + info.type + "' from '" + origin_ +
                             "' is already registered by '" + existing->origin + "'");
  entries_.emplace(info.type, RegisteredProcessor{&info, std::move(factory), origin_});
}

std::unique_ptr<Processor> ProcessorRegistry::create(std::string_view type) const {
  auto* entry = find(type);
  return entry ? entry->create() : nullptr;
}

const RegisteredProcessor* ProcessorRegistry::find(std::string_view type) const {
  auto it = entries_.find(type);
  return it == entries_.end() ? nullptr : &it->second;
}

std::vector<const RegisteredProcessor*> ProcessorRegistry::all() const {
  std::vector<const RegisteredProcessor*> out;
  for (auto& [type, entry] : entries_) out.push_back(&entry);
  return out;
}

}  // namespace voxflow
