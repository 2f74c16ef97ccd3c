#pragma once
// A named, typed, serialisable parameter of a processor.
//
// One declaration drives everything about a property: its JSON form
// (toJson/fromJson), its validation (fromJson refuses a wrong type or an
// out-of-range value with a message and changes nothing), what the CLI lists
// (describe) and which editor widget shows it (accept a PropertyVisitor).
// A change notifies the owning processor, which invalidates itself at the
// property's level and lets the network follow property links.
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "voxflow/graph/invalidation.h"
#include "voxflow/workspace/serialize_context.h"

namespace voxflow {

class Processor;
class PropertyVisitor;
class Event;

class Property {
 public:
  Property(std::string id, std::string displayName,
           InvalidationLevel level = InvalidationLevel::InvalidOutput);
  virtual ~Property() = default;
  Property(const Property&) = delete;
  Property& operator=(const Property&) = delete;

  const std::string& id() const { return id_; }
  const std::string& displayName() const { return displayName_; }
  const std::string& description() const { return description_; }
  void setDescription(std::string d) { description_ = std::move(d); }
  // The unit of a number ("mm", "px", "s", "degrees", "fraction of the data
  // range"); empty where a value has none. Shown beside the description in
  // the editor, `voxflow processors` and Python's help().
  const std::string& unit() const { return unit_; }
  void setUnit(std::string u) { unit_ = std::move(u); }
  // Both at once, the usual way a processor documents a property.
  void document(std::string description, std::string unit = {}) {
    description_ = std::move(description);
    unit_ = std::move(unit);
  }
  InvalidationLevel invalidationLevel() const { return level_; }
  void setInvalidationLevel(InvalidationLevel l) { level_ = l; }
  Processor* owner() const { return owner_; }

  // Whether the value changed since its processor last ran successfully
  // (true until the first run), so process() can redo only what a change
  // affects instead of keeping private change keys.
  bool isModified() const { return modified_; }

  // A derived property is computed by its processor from other values in
  // the derived stage (Processor::updateDerived), before anything runs. It
  // is read-only in the editor, never saved, and may only be the source of
  // a link, never its target.
  bool isDerived() const { return derived_; }
  void setDerived(bool derived = true) { derived_ = derived; }

  // An int property that is a time step offers itself as the network's
  // time: what drives time when a workspace names nothing (see
  // Network::timeProperties). A step selector's step is the time; a
  // source's own step only where no selector exists (OnlyIfNoOther).
  enum class TimeOffer { None, OnlyIfNoOther, Yes };
  TimeOffer timeOffer() const { return timeOffer_; }
  void setTimeOffer(TimeOffer offer) { timeOffer_ = offer; }

  // When a property applies: a test of its processor's other values and
  // the same condition in words ("source is phantom"), declared once with
  // the property (OptionProperty::isOneOf makes the common kind). The
  // editor shows only properties that apply; one that does not keeps its
  // value, is saved, linked and set as ever, so workspaces are unaffected.
  struct Visibility {
    std::function<bool()> applies;
    std::string condition;
  };
  void showWhen(Visibility rule) { visibility_ = std::move(rule); }
  bool isVisible() const { return !visibility_.applies || visibility_.applies(); }
  // The condition in words; empty for a property that always applies.
  const std::string& visibilityCondition() const { return visibility_.condition; }

  // "bool", "int", "float", "vec3", "color", "option", "string", "path",
  // "camera", "transfer_function", ...: the type in JSON listings; two
  // properties of the same type name can be linked.
  virtual std::string_view typeName() const = 0;

  virtual nlohmann::json toJson(const SerializeContext& ctx = {}) const = 0;
  virtual nlohmann::json defaultJson(const SerializeContext& ctx = {}) const = 0;
  virtual bool isDefault() const = 0;
  virtual void resetToDefault() = 0;
  // Validates `value` and applies it. On a problem returns what is wrong
  // ("expected a number, got a string", "12 is outside [0, 8]") and leaves
  // the property unchanged.
  virtual std::optional<std::string> fromJson(const nlohmann::json& value,
                                              const SerializeContext& ctx = {}) = 0;
  // Parses command-line text (`--set proc.prop=TEXT`): JSON when it parses
  // as JSON, a comma list as an array ("1,2,3"), otherwise a plain string.
  virtual std::optional<std::string> setFromString(std::string_view text,
                                                   const SerializeContext& ctx = {});

  // {"id", "type", "display_name", "default", ...}: plus min/max, options,
  // "shown_when" (the visibility condition).
  virtual nlohmann::json describe() const;

  virtual bool canLinkTo(const Property& other) const { return typeName() == other.typeName(); }
  // Takes over the value of a linkable property (used by property links).
  virtual void copyValueFrom(const Property& other);

  virtual void accept(PropertyVisitor& visitor) = 0;

  // Interactive properties (a camera's trackball) consume events that reach
  // their processor. Default: ignore.
  virtual void handleEvent(Event&) {}

 protected:
  // Call after every change of the value: invalidates the owner and
  // propagates links. Does nothing before the property is added to a processor.
  void notifyChanged();

 private:
  friend class Processor;
  std::string id_;
  std::string displayName_;
  std::string description_;
  std::string unit_;
  InvalidationLevel level_;
  Processor* owner_ = nullptr;
  bool modified_ = true;
  bool derived_ = false;
  TimeOffer timeOffer_ = TimeOffer::None;
  Visibility visibility_;
};

// "expected a number, got a string": the JSON type name of a value.
std::string jsonTypeName(const nlohmann::json& value);

}  // namespace voxflow
