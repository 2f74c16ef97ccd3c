#include "labels/label_styles.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace voxflow {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what);
}

float unitNumber(const nlohmann::json& j, const std::string& where, const std::string& what) {
  if (!j.is_number()) fail(where, what + " must be a number in 0..1, got " + j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < 0.0 || v > 1.0) fail(where, what + " must lie in 0..1, got " + j.dump());
  return static_cast<float>(v);
}

bool boolean(const nlohmann::json& j, const std::string& where, const std::string& what) {
  if (!j.is_boolean()) fail(where, what + " must be true or false, got " + j.dump());
  return j.get<bool>();
}

}  // namespace

LabelStyles::LabelStyles(const LabelTable& table, const std::string& settings, const std::string& where) {
  for (const Label& l : table.labels())
    styles_.push_back({l.value, l.name, glm::vec3(l.color), l.visible, 1.0f, false});
  const bool blank = std::all_of(settings.begin(), settings.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
  if (blank) return;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(settings);
  } catch (const nlohmann::json::parse_error& e) {
    fail(where, std::string("not JSON: ") + e.what());
  }
  if (!j.is_array()) fail(where, "expected a JSON array of {\"label\": value or name, ...}, got " + j.dump());
  for (std::size_t i = 0; i < j.size(); ++i) {
    const nlohmann::json& entry = j[i];
    const std::string at = where + " entry " + std::to_string(i);
    if (!entry.is_object() || !entry.contains("label")) fail(at, "expected an object with \"label\", got " + entry.dump());
    const nlohmann::json& key = entry["label"];
    LabelStyle* style = nullptr;
    if (key.is_number_unsigned()) {
      const auto value = key.get<std::uint64_t>();
      for (LabelStyle& s : styles_)
        if (s.value == value) style = &s;
    } else if (key.is_string()) {
      for (LabelStyle& s : styles_)
        if (s.name == key.get<std::string>()) style = &s;
    } else {
      fail(at, "\"label\" must be a label value (an integer >= 0) or a name, got " + key.dump());
    }
    if (!style) {
      std::string known;
      for (const LabelStyle& s : styles_) known += (known.empty() ? "" : ", ") + std::to_string(s.value) + " " + s.name;
      fail(at, "the volume has no label " + key.dump() + " (its labels: " + (known.empty() ? "none" : known) + ")");
    }
    for (const auto& [name, value] : entry.items()) {
      if (name == "label") continue;
      if (name == "visible") style->visible = boolean(value, at, "\"visible\"");
      else if (name == "highlight") style->highlight = boolean(value, at, "\"highlight\"");
      else if (name == "opacity") style->opacity = unitNumber(value, at, "\"opacity\"");
      else if (name == "color") {
        if (!value.is_array() || (value.size() != 3 && value.size() != 4))
          fail(at, "\"color\" must be [r, g, b] in 0..1, got " + value.dump());
        for (int c = 0; c < 3; ++c) style->color[c] = unitNumber(value[static_cast<std::size_t>(c)], at, "\"color\"");
      } else {
        fail(at, "unknown key \"" + name + "\" (known: label, visible, opacity, highlight, color)");
      }
    }
  }
}

LabelTable LabelStyles::presentLabels(const Volume& volume, const std::string& where) {
  if (!volume.isLabelMap())
    fail(where, "the volume is not a label map (it has no label table: read a segmentation, or the heart-labels phantom)");
  // Every label of the table (a time step may lack one that settings name)
  // and every value present.
  std::vector<std::uint32_t> values = volume.distinctValues();
  for (const Label& l : volume.labels()->labels()) values.push_back(l.value);
  return LabelTable::covering(values, *volume.labels());
}

const LabelStyle* LabelStyles::find(std::uint32_t value) const {
  auto it = std::lower_bound(styles_.begin(), styles_.end(), value,
                             [](const LabelStyle& s, std::uint32_t v) { return s.value < v; });
  return it != styles_.end() && it->value == value ? &*it : nullptr;
}

bool LabelStyles::anyHighlighted() const {
  return std::any_of(styles_.begin(), styles_.end(), [](const LabelStyle& s) { return s.highlight && s.visible; });
}

float LabelStyles::effectiveOpacity(const LabelStyle& style, float contextOpacity) const {
  if (!style.visible) return 0.0f;
  return style.opacity * (anyHighlighted() && !style.highlight ? contextOpacity : 1.0f);
}

}  // namespace voxflow
