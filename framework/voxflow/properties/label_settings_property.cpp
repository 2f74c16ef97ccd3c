#include "voxflow/properties/label_settings_property.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "voxflow/data/volume.h"
#include "voxflow/io/json_parse.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/json_number.h"
#include "voxflow/properties/property_visitor.h"
#include "voxflow/properties/shortest_float.h"

namespace voxflow {
namespace {

constexpr const char* kKnownKeys = "label, layer, visible, opacity, highlight, color";

// The index of an earlier entry that names a label exactly as entries[i]
// does, or npos.
std::size_t earlierSameLabel(const std::vector<LabelOverride>& entries, std::size_t i) {
  for (std::size_t k = 0; k < i; ++k)
    if (entries[k].label == entries[i].label && entries[k].layer == entries[i].layer) return k;
  return std::string::npos;
}

std::optional<std::string> parseBool(const nlohmann::json& j, const char* key, std::optional<bool>& out) {
  if (!j.is_boolean()) return std::string("\"") + key + "\" must be true or false, got " + jsonText(j);
  out = j.get<bool>();
  return std::nullopt;
}

std::optional<std::string> parseUnit(const nlohmann::json& j, const char* key, float& out) {
  if (!j.is_number()) return std::string("\"") + key + "\" must be a number in 0..1, got " + jsonText(j);
  if (numberFromJson<float>(j, out, 0.0f, 1.0f))
    return std::string("\"") + key + "\" must lie in 0..1, got " + jsonText(j);
  return std::nullopt;
}

std::optional<std::string> parseLayer(const nlohmann::json& j, std::optional<int>& out) {
  int layer = 0;
  if (!j.is_number() || numberFromJson<int>(j, layer, 0, Volume::kMaxChannels - 1))
    return "\"layer\" must be a layer number from 0 to " + std::to_string(Volume::kMaxChannels - 1) + ", got " +
           jsonText(j);
  out = layer;
  return std::nullopt;
}

std::optional<std::string> parseColor(const nlohmann::json& j, std::optional<glm::vec3>& out) {
  if (j.is_string()) {
    const std::string text = j.get<std::string>();
    const auto c = text.size() == 7 ? parseHexColor(text) : std::nullopt;
    if (!c) return "\"color\" must be [r, g, b] in 0..1 or \"#rrggbb\", got " + jsonText(j);
    out = glm::vec3(*c);
    return std::nullopt;
  }
  if (!j.is_array() || (j.size() != 3 && j.size() != 4))
    return "\"color\" must be [r, g, b] in 0..1 or \"#rrggbb\", got " + jsonText(j);
  glm::vec3 c;
  for (int i = 0; i < 3; ++i)
    if (parseUnit(j[static_cast<std::size_t>(i)], "color", c[i])) return "\"color\" components must lie in 0..1, got " + jsonText(j);
  // An alpha would read as if it made the label see-through; it does not
  // (opacity does), so only the 1 that a full RGBA colour carries is taken.
  if (j.size() == 4 && !(j[3].is_number() && j[3].get<double>() == 1.0))
    return "\"color\" has the alpha " + jsonText(j[3]) + ", which is not used: give [r, g, b] and set \"opacity\"";
  out = c;
  return std::nullopt;
}

// One entry of the list; what is wrong without saying which entry.
std::optional<std::string> parseEntry(const nlohmann::json& entry, LabelOverride& out) {
  if (!entry.is_object() || !entry.contains("label"))
    return "expected an object with \"label\" (a label value or name), got " + jsonText(entry);
  const nlohmann::json& key = entry["label"];
  if (key.is_string()) {
    if (key.get<std::string>().empty()) return "\"label\" is an empty name";
    out.label = key.get<std::string>();
  } else {
    std::uint32_t value = 0;
    if (!key.is_number() || numberFromJson<std::uint32_t>(key, value))
      return "\"label\" must be a label value (an integer from 0 to 4294967295) or a name, got " + jsonText(key);
    out.label = value;
  }
  for (const auto& [name, value] : entry.items()) {
    std::optional<std::string> err;
    if (name == "label") continue;
    if (name == "layer") err = parseLayer(value, out.layer);
    else if (name == "visible") err = parseBool(value, "visible", out.visible);
    else if (name == "highlight") err = parseBool(value, "highlight", out.highlight);
    else if (name == "opacity") {
      float o = 1.0f;
      err = parseUnit(value, "opacity", o);
      if (!err) out.opacity = o;
    } else if (name == "color") err = parseColor(value, out.color);
    else err = "unknown key \"" + name + "\" (known: " + kKnownKeys + ")";
    if (err) return err;
  }
  return std::nullopt;
}

}  // namespace

bool LabelOverride::names(const Label& l) const {
  if (layer && *layer != l.layer) return false;
  if (const auto* value = std::get_if<std::uint32_t>(&label)) return *value == l.value;
  return std::get<std::string>(label) == l.name;
}

std::string LabelOverride::labelText() const {
  const std::string inLayer = layer ? " in layer " + std::to_string(*layer) : std::string();
  if (const auto* value = std::get_if<std::uint32_t>(&label)) return std::to_string(*value) + inLayer;
  return nlohmann::json(std::get<std::string>(label)).dump() + inLayer;
}

LabelSettings::LabelSettings(std::vector<LabelOverride> entries) : entries_(std::move(entries)) {
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (earlierSameLabel(entries_, i) != std::string::npos)
      throw std::invalid_argument("label settings: label " + entries_[i].labelText() + " is named twice");
}

const LabelOverride* LabelSettings::find(const Label& label) const {
  for (const LabelOverride& e : entries_)
    if (e.names(label)) return &e;
  return nullptr;
}

LabelSettings LabelSettings::edited(const Label& label, const std::function<void(LabelOverride&)>& change) const {
  LabelSettings out = *this;
  auto it = std::find_if(out.entries_.begin(), out.entries_.end(), [&](const LabelOverride& e) { return e.names(label); });
  if (it == out.entries_.end()) {
    LabelOverride added;
    added.label = label.value;
    if (label.layer != 0) added.layer = label.layer;
    out.entries_.push_back(added);
    it = out.entries_.end() - 1;
  }
  change(*it);
  if (it->visible == label.visible) it->visible.reset();
  if (it->opacity == 1.0f) it->opacity.reset();
  if (it->highlight == false) it->highlight.reset();
  if (it->color == glm::vec3(label.color)) it->color.reset();
  if (it->changesNothing()) out.entries_.erase(it);
  return out;
}

nlohmann::json LabelSettings::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const LabelOverride& e : entries_) {
    nlohmann::json o;
    if (const auto* value = std::get_if<std::uint32_t>(&e.label)) o["label"] = *value;
    else o["label"] = std::get<std::string>(e.label);
    if (e.layer) o["layer"] = *e.layer;
    if (e.visible) o["visible"] = *e.visible;
    if (e.opacity) o["opacity"] = jsonNumber(*e.opacity);
    if (e.highlight) o["highlight"] = *e.highlight;
    if (e.color) o["color"] = {jsonNumber(e.color->r), jsonNumber(e.color->g), jsonNumber(e.color->b)};
    list.push_back(std::move(o));
  }
  return list;
}

std::optional<std::string> LabelSettings::fromJson(const nlohmann::json& j, LabelSettings& out) {
  nlohmann::json list = j;
  if (j.is_string()) {
    // The string property's form: the list as text, blank for none.
    const std::string& text = j.get_ref<const std::string&>();
    if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); })) {
      out = LabelSettings();
      return std::nullopt;
    }
    list = parseJsonOrDiscarded(text);
    if (list.is_discarded()) return "expected a list of {\"label\": value or name, ...}; the text is not JSON: " + jsonText(j);
  }
  if (!list.is_array())
    return "expected a list of {\"label\": value or name, ...}, got " + jsonTypeName(list) + " " + jsonText(list);
  std::vector<LabelOverride> entries;
  for (std::size_t i = 0; i < list.size(); ++i) {
    LabelOverride e;
    const std::string at = "entry " + std::to_string(i);
    if (auto err = parseEntry(list[i], e)) {
      // Name the label where the entry got as far as naming one.
      const bool named = list[i].is_object() && list[i].contains("label") &&
                         (list[i]["label"].is_string() || list[i]["label"].is_number());
      return at + (named ? " (label " + jsonText(list[i]["label"]) + ")" : std::string()) + ": " + *err;
    }
    entries.push_back(std::move(e));
    if (const std::size_t k = earlierSameLabel(entries, i); k != std::string::npos)
      return at + " (label " + entries[i].labelText() + "): the label is also set by entry " + std::to_string(k) +
             "; give each label one entry";
  }
  out = LabelSettings(std::move(entries));
  return std::nullopt;
}

LabelSettingsProperty::LabelSettingsProperty(std::string id, std::string displayName, LabelSettings defaultValue,
                                             InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(displayName), std::move(defaultValue), level) {
  setDescription(
      "Per-label changes to the label table, as a list: [{\"label\": \"lung\", \"visible\": false}, {\"label\": 7, "
      "\"opacity\": 0.5, \"highlight\": true, \"color\": [1, 0, 0]}]; label is the value or the name (with \"layer\" "
      "where layers of overlapping segments share a value).");
}

nlohmann::json LabelSettingsProperty::describe() const {
  nlohmann::json j = ValueProperty::describe();
  j["keys"] = {"label", "layer", "visible", "opacity", "highlight", "color"};
  return j;
}

void LabelSettingsProperty::accept(PropertyVisitor& v) { v.visit(*this); }

}  // namespace voxflow
