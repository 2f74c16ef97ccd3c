#include "labels/label_styles.h"

#include <algorithm>
#include <stdexcept>

namespace voxflow {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what);
}

}  // namespace

LabelStyles::LabelStyles(const LabelTable& table, const LabelSettings& settings, const std::string& where) {
  for (const Label& l : table.labels())
    styles_.push_back({l.value, l.name, glm::vec3(l.color), l.visible, 1.0f, false});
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
      if (found != std::string::npos)
        fail(at, "the name is shared by labels " + std::to_string(styles_[found].value) + " and " +
                     std::to_string(styles_[k].value) + ": give the value instead");
      found = k;
    }
    if (found == std::string::npos) {
      std::string known;
      for (const LabelStyle& s : styles_) known += (known.empty() ? "" : ", ") + std::to_string(s.value) + " " + s.name;
      fail(at, "the volume has no label " + entry.labelText() + " (its labels: " + (known.empty() ? "none" : known) + ")");
    }
    if (setBy[found] != std::string::npos)
      fail(at, "label " + std::to_string(styles_[found].value) + " is also set by entry " + std::to_string(setBy[found]) +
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
