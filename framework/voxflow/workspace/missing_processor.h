#pragma once
// A placeholder for a processor whose type the registry does not know (its
// plugin is not loaded). Loading a workspace keeps such a processor as this
// node instead of dropping it: its properties (as raw JSON), its editor
// data, its connections (through generic ports made for them) and its links
// survive, and saving writes its entry back as it was read. It never runs;
// its status says what is missing. When the plugin is loaded later,
// replacePlaceholders (workspace.h) turns it into the real processor.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "voxflow/graph/generic_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

// A property of a missing processor: any JSON value, kept as it was.
class OpaqueProperty : public Property {
 public:
  OpaqueProperty(std::string id, nlohmann::json value) : Property(id, id), value_(std::move(value)) {}
  std::string_view typeName() const override { return "unknown"; }
  nlohmann::json toJson(const SerializeContext& = {}) const override { return value_; }
  nlohmann::json defaultJson(const SerializeContext& = {}) const override { return nullptr; }
  bool isDefault() const override { return value_.is_null(); }
  void resetToDefault() override { value_ = nullptr; }
  std::optional<std::string> fromJson(const nlohmann::json& value, const SerializeContext& = {}) override {
    if (value == value_) return std::nullopt;
    value_ = value;
    notifyChanged();
    return std::nullopt;
  }
  // Its real type is unknown: it takes whatever it is linked to.
  bool canLinkTo(const Property&) const override { return true; }
  void accept(PropertyVisitor& visitor) override;

 private:
  nlohmann::json value_;
};

// Owns the ProcessorInfo the Processor base refers to (constructed first).
struct MissingProcessorInfo {
  ProcessorInfo missingInfo;
};

class MissingProcessor : private MissingProcessorInfo, public Processor {
 public:
  // `entry` is the processor's workspace entry (id, type, properties, ...).
  explicit MissingProcessor(nlohmann::ordered_json entry);

  const std::string& missingType() const { return missingInfo.type; }
  // The plugin the workspace says the type came from, or empty.
  std::string plugin() const;
  // The entry to save: as loaded, with the current id, property values and
  // editor data.
  nlohmann::ordered_json entryToSave() const;
  // The version of its module the workspace was saved with: saved back with
  // it, since this program does not know the module.
  int moduleVersion() const { return moduleVersion_; }
  void setModuleVersion(int version) { moduleVersion_ = version; }

  // Ports and properties are made on demand, for the connections and links
  // that name them; the data type is that of the other end (null: the other
  // end is a placeholder too, and the type is unknown).
  Inport& inportFor(const std::string& name, const Port* from);
  Outport& outportFor(const std::string& name, const Port* to);
  Property& propertyFor(const std::string& id);

 protected:
  void process(EvaluationContext&) override {}
  std::optional<std::string> notReadyReason() const override;

 private:
  nlohmann::ordered_json entry_;
  int moduleVersion_ = 1;
  std::vector<std::unique_ptr<GenericInport>> ownedInports_;
  std::vector<std::unique_ptr<GenericOutport>> ownedOutports_;
  std::vector<std::unique_ptr<OpaqueProperty>> ownedProperties_;
};

}  // namespace voxflow
