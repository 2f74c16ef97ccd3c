#include "voxflow/workspace/missing_processor.h"

#include "voxflow/properties/property_visitor.h"

namespace voxflow {

void OpaqueProperty::accept(PropertyVisitor& visitor) { visitor.visitOther(*this); }

MissingProcessor::MissingProcessor(nlohmann::ordered_json entry)
    : MissingProcessorInfo{ProcessorInfo{entry.value("type", std::string()), entry.value("type", std::string()),
                                         "Missing",
                                         "A processor whose type is not known here (its plugin is not loaded); "
                                         "kept as it was so that nothing is lost."}},
      Processor(missingInfo),
      entry_(std::move(entry)) {
  if (entry_.contains("properties") && entry_["properties"].is_object())
    for (const auto& [key, value] : entry_["properties"].items()) {
      ownedProperties_.push_back(std::make_unique<OpaqueProperty>(key, nlohmann::json::parse(value.dump())));
      addProperty(*ownedProperties_.back());
    }
  if (entry_.contains("editor")) editorData() = nlohmann::json::parse(entry_["editor"].dump());
}

std::string MissingProcessor::plugin() const {
  return entry_.contains("plugin") && entry_["plugin"].is_string() ? entry_["plugin"].get<std::string>() : "";
}

std::optional<std::string> MissingProcessor::notReadyReason() const {
  const std::string from = plugin().empty() ? "a plugin that is not loaded" : "plugin '" + plugin() + "', which is not loaded";
  return "missing: " + missingType() + ", from " + from;
}

nlohmann::ordered_json MissingProcessor::entryToSave() const {
  nlohmann::ordered_json out = entry_;
  out["id"] = id();
  nlohmann::ordered_json props = nlohmann::ordered_json::object();
  for (const auto& p : ownedProperties_)
    if (!p->isDefault()) props[p->id()] = nlohmann::ordered_json::parse(p->toJson().dump());
  if (props.empty()) out.erase("properties");
  else out["properties"] = std::move(props);
  if (editorData().empty()) out.erase("editor");
  else out["editor"] = nlohmann::ordered_json::parse(editorData().dump());
  return out;
}

namespace {
std::string typeOf(const Port* other) { return other ? std::string(other->dataType()) : "unknown"; }
glm::vec3 colorOf(const Port* other) { return other ? other->dataColor() : glm::vec3(0.5f); }
}  // namespace

Inport& MissingProcessor::inportFor(const std::string& name, const Port* from) {
  if (Inport* existing = inport(name)) return *existing;
  ownedInports_.push_back(std::make_unique<GenericInport>(name, typeOf(from), colorOf(from), "of the missing type",
                                                          true, Inport::Kind::Multi));
  addPort(*ownedInports_.back());
  return *ownedInports_.back();
}

Outport& MissingProcessor::outportFor(const std::string& name, const Port* to) {
  if (Outport* existing = outport(name)) return *existing;
  ownedOutports_.push_back(std::make_unique<GenericOutport>(name, typeOf(to), colorOf(to), "of the missing type"));
  addPort(*ownedOutports_.back());
  return *ownedOutports_.back();
}

Property& MissingProcessor::propertyFor(const std::string& id) {
  if (Property* existing = property(id)) return *existing;
  ownedProperties_.push_back(std::make_unique<OpaqueProperty>(id, nullptr));
  addProperty(*ownedProperties_.back());
  return *ownedProperties_.back();
}

}  // namespace voxflow
