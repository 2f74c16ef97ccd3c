#include "voxflow/plugin/processor_registry.h"

#include <stdexcept>

namespace voxflow {

namespace {
std::string describeOrigin(const std::string& origin, const std::string& file) {
  return "module '" + origin + "' (" + (file.empty() ? std::string("built in") : file) + ")";
}
}  // namespace

std::string TypeConflict::message() const {
  return "processor type '" + type + "' of " + describeOrigin(refusedOrigin, refusedFile) +
         " is already registered by " + describeOrigin(keptOrigin, keptFile) + "; keeping the first";
}

bool ProcessorRegistry::add(const ProcessorInfo& info, ProcessorFactory factory) {
  if (auto* existing = find(info.type)) {
    conflicts_.push_back({info.type, existing->origin, existing->file.string(), origin_, file_.string()});
    return false;
  }
  // Every caller of a factory (create(), `voxflow processors`, the editor's
  // list) gets a processor or an exception: a plugin's factory that returns
  // null is named here instead of being dereferenced somewhere else.
  ProcessorFactory checked = [factory = std::move(factory), type = info.type, origin = origin_, file = file_] {
    auto made = factory();
    if (!made)
      throw std::runtime_error("the factory of processor type '" + type + "' from " +
                               describeOrigin(origin, file.string()) + " made no processor (it returned null)");
    return made;
  };
  entries_.emplace(info.type, RegisteredProcessor{&info, std::move(checked), origin_, file_, builtIn_});
  return true;
}

std::unique_ptr<Processor> ProcessorRegistry::create(std::string_view type) const {
  auto* entry = find(type);
  if (!entry) return nullptr;
  // A factory is a plugin's code: whatever it throws leaves here as a
  // std::exception that names the type and where it came from.
  try {
    return entry->create();
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    throw std::runtime_error("creating a processor of type '" + entry->info->type + "' from " +
                             describeOrigin(entry->origin, entry->file.string()) +
                             " threw an exception that is not a std::exception");
  }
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

std::size_t ProcessorRegistry::removeOrigin(std::string_view origin) {
  if (auto it = modules_.find(origin); it != modules_.end()) modules_.erase(it);
  return std::erase_if(entries_, [&](const auto& kv) { return kv.second.origin == origin; });
}

}  // namespace voxflow
