#pragma once
// Per-label changes to a label map's table (data/label_table.h): which
// labels are drawn, how opaque, which are highlighted, which recoloured. The
// labels module's processors each declare one (LabelRenderer,
// LabelSliceOverlay, LabelToMesh, LabelLegend); the editor lists the labels
// with a colour swatch, a visibility box and an opacity slider each.
//
// One property holds the changes of every label, because a property per
// label cannot be declared once: the labels come with the data. Its JSON is
// a list with one object per label to change:
//
//   [{"label": "myocardium", "highlight": true},
//    {"label": 2, "visible": false},
//    {"label": 6, "opacity": 0.5, "color": [1, 0, 0]}]
//
// "label" is the label's value or its name in the volume's table; in a
// label map of several layers (overlapping segments) "layer" picks the layer
// of a value that more than one layer uses. The other keys are optional: visible (bool), opacity (0..1), highlight (bool), color
// ([r, g, b] in 0..1 or "#rrggbb"; an alpha of 1 may follow, any other alpha
// is refused, since opacity is its own key). [] changes nothing. Loading
// also takes the list as a JSON string ("" for none): the property was a
// string property before, and workspaces saved then hold that.
//
// fromJson refuses, naming the entry and its label, an unknown key, a value
// of the wrong kind or outside its range, and a label named twice: a typo
// must never leave a label silently as it was. Whether the volume has the
// label named is known only with the data; the processor checks it when it
// applies the settings (processors/labels/label_styles.h).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/label_table.h"
#include "voxflow/properties/value_property.h"

namespace voxflow {

// What one entry changes about one label; an unset field keeps the table's.
struct LabelOverride {
  // The label: its value, or its name as the table spells it.
  std::variant<std::uint32_t, std::string> label = std::uint32_t{0};
  // The layer the label is in; unset: any layer (label_table.h).
  std::optional<int> layer;
  std::optional<bool> visible;
  std::optional<float> opacity;
  std::optional<bool> highlight;
  std::optional<glm::vec3> color;

  // Whether this entry is about `l` (its value or its name, in its layer
  // where the entry gives one).
  bool names(const Label& l) const;
  // The label as written: 3, "lung" or 1 in layer 2 (JSON text, for messages).
  std::string labelText() const;
  bool changesNothing() const { return !visible && !opacity && !highlight && !color; }
  bool operator==(const LabelOverride&) const = default;
};

class LabelSettings {
 public:
  LabelSettings() = default;
  // Throws std::invalid_argument where two entries name the same label
  // the same way (what fromJson refuses too).
  explicit LabelSettings(std::vector<LabelOverride> entries);

  const std::vector<LabelOverride>& entries() const { return entries_; }
  bool empty() const { return entries_.empty(); }
  // The entry about `label` (by its value or its name); nullptr if none is.
  const LabelOverride* find(const Label& label) const;

  // These settings with `change` made to `label`'s entry, one naming the
  // label by its value added where none is about it. What the entry then
  // says that `label` already is (its table colour and visibility, opacity
  // 1, no highlight) is dropped, and an entry left changing nothing is
  // removed: the list holds only real changes, so a saved workspace shows
  // what the user changed and nothing else.
  LabelSettings edited(const Label& label, const std::function<void(LabelOverride&)>& change) const;

  nlohmann::json toJson() const;
  // Parses either form (see above) into `out`; on a problem returns what is
  // wrong and leaves `out` unchanged.
  static std::optional<std::string> fromJson(const nlohmann::json& j, LabelSettings& out);

  bool operator==(const LabelSettings&) const = default;

 private:
  std::vector<LabelOverride> entries_;
};

class LabelSettingsProperty : public ValueProperty<LabelSettings> {
 public:
  // Documented with the list's keys (document() replaces that where a
  // processor has more to say).
  LabelSettingsProperty(std::string id, std::string displayName, LabelSettings defaultValue = {},
                        InvalidationLevel level = InvalidationLevel::InvalidOutput);

  std::string_view typeName() const override { return "label_settings"; }
  void accept(PropertyVisitor& v) override;
  nlohmann::json describe() const override;

  // The labels the processor's input has (its table and every value it
  // holds), set by the processor in process() so that the editor can list
  // them; null until then. Never saved; setting it changes and invalidates
  // nothing, as NumericProperty::setDataRange.
  void setAvailable(std::shared_ptr<const LabelTable> labels) { available_ = std::move(labels); }
  const std::shared_ptr<const LabelTable>& available() const { return available_; }

 protected:
  nlohmann::json valueToJson(const LabelSettings& v, const SerializeContext&) const override { return v.toJson(); }
  std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                           LabelSettings& out) const override {
    return LabelSettings::fromJson(j, out);
  }

 private:
  std::shared_ptr<const LabelTable> available_;
};

}  // namespace voxflow
