#include "labels/label_styles.h"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <variant>

namespace voxflow {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what);
}

// 3, or 3 (layer 1) in a label map of several layers.
std::string labelText(const LabelStyle& s) {
  return std::to_string(s.value) + (s.layer != 0 ? " (layer " + std::to_string(s.layer) + ")" : std::string());
}

}  // namespace

LabelStyles::LabelStyles(const LabelTable& table, const LabelSettings& settings, const std::string& where) {
  for (const Label& l : table.labels())
    styles_.push_back({l.value, l.layer, l.name, glm::vec3(l.color), l.visible, 1.0f, false});
  // Which entry set each label, so that a second one (by name where the
  // first gave the value) is refused rather than one silently winning.
  std::vector<std::size_t> setBy(styles_.size(), std::string::npos);
  const auto& entries = settings.entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LabelOverride& entry = entries[i];
    const std::string at = where + " entry " + std::to_string(i) + " (label " + entry.labelText() + ")";
    std::size_t found = std::string::npos;
    for (std::size_t k = 0; k < styles_.size(); ++k) {
      if (!entry.names(table.labels()[k])) continue;
      if (found != std::string::npos) {
        if (std::holds_alternative<std::uint32_t>(entry.label))
          fail(at, "layers " + std::to_string(styles_[found].layer) + " and " + std::to_string(styles_[k].layer) +
                       " both have a label " + std::to_string(styles_[k].value) + " ('" + styles_[found].name +
                       "', '" + styles_[k].name + "'): give \"layer\" as well, or the name");
        fail(at, "the name is shared by labels " + labelText(styles_[found]) + " and " + labelText(styles_[k]) +
                     ": give the value instead");
      }
      found = k;
    }
    if (found == std::string::npos) {
      std::string known;
      for (const LabelStyle& s : styles_) known += (known.empty() ? "" : ", ") + labelText(s) + " " + s.name;
      fail(at, "the volume has no label " + entry.labelText() + " (its labels: " + (known.empty() ? "none" : known) + ")");
    }
    if (setBy[found] != std::string::npos)
      fail(at, "label " + labelText(styles_[found]) + " is also set by entry " + std::to_string(setBy[found]) +
                   "; give each label one entry");
    setBy[found] = i;
    LabelStyle& style = styles_[found];
    if (entry.visible) style.visible = *entry.visible;
    if (entry.opacity) style.opacity = *entry.opacity;
    if (entry.highlight) style.highlight = *entry.highlight;
    if (entry.color) style.color = *entry.color;
  }
}

LabelTable LabelStyles::presentLabels(const Volume& volume, const std::string& where) {
  if (!volume.isLabelMap())
    fail(where, "the volume is not a label map (it has no label table: read a segmentation, or the heart-labels phantom)");
  // Every label of the table (a time step may lack one that settings name)
  // and every value present.
  std::vector<std::vector<std::uint32_t>> values(static_cast<std::size_t>(volume.channels()));
  for (int layer = 0; layer < volume.channels(); ++layer) values[static_cast<std::size_t>(layer)] = volume.distinctValues(layer);
  for (const Label& l : volume.labels()->labels()) values[static_cast<std::size_t>(l.layer)].push_back(l.value);
  return LabelTable::covering(values, *volume.labels());
}

const LabelStyle* LabelStyles::find(std::uint32_t value, int layer) const {
  auto it = std::lower_bound(styles_.begin(), styles_.end(), std::pair{layer, value},
                             [](const LabelStyle& s, const std::pair<int, std::uint32_t>& key) {
                               return s.layer != key.first ? s.layer < key.first : s.value < key.second;
                             });
  return it != styles_.end() && it->value == value && it->layer == layer ? &*it : nullptr;
}

std::uint32_t LabelStyles::maxValue() const {
  std::uint32_t m = 0;
  for (const LabelStyle& s : styles_) m = std::max(m, s.value);
  return m;
}

bool LabelStyles::anyHighlighted() const {
  return std::any_of(styles_.begin(), styles_.end(), [](const LabelStyle& s) { return s.highlight && s.visible; });
}

float LabelStyles::effectiveOpacity(const LabelStyle& style, float contextOpacity) const {
  if (!style.visible) return 0.0f;
  return style.opacity * (anyHighlighted() && !style.highlight ? contextOpacity : 1.0f);
}

}  // namespace voxflow
