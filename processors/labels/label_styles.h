#pragma once
// How each label of a label map is drawn: its table entry (name, colour,
// visible) with the overrides of a processor's `label_settings` property.
//
// One property holds the settings of every label, because a property per
// label cannot be declared once (labels come with the data). It is a
// StringProperty with a JSON array, one object per label to change:
//
//   [{"label": "myocardium", "highlight": true},
//    {"label": 2, "visible": false},
//    {"label": 6, "opacity": 0.5, "color": [1, 0, 0]}]
//
// "label" is the value or the name in the volume's label table; the other
// keys are optional: visible (bool), opacity (0..1), highlight (bool),
// color ([r, g, b] or [r, g, b, a] in 0..1; a is ignored, opacity is
// separate). An empty string or [] keeps the table as it is. A label that
// the table does not have, an unknown key or a value of the wrong kind is an
// error naming the property and the entry: a typo must not silently leave
// a label as it was.
//
// Values present in the volume that the table does not name get
// LabelTable::covering's "Label N" in LabelTable::defaultColor(N) (so they
// are drawn, and can be set by their value); 0 stays background unless the
// table names it.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/volume.h"

namespace voxflow {

struct LabelStyle {
  std::uint32_t value = 0;
  std::string name;
  glm::vec3 color{1.0f};
  bool visible = true;
  float opacity = 1.0f;
  bool highlight = false;
};

class LabelStyles {
 public:
  LabelStyles() = default;
  // The styles of `table`'s labels with `settings` applied (see above).
  // `where` names the property in messages ("LabelRenderer 'label_settings'").
  // Throws std::runtime_error for settings that do not parse or fit.
  LabelStyles(const LabelTable& table, const std::string& settings, const std::string& where);

  // The table of a label map with a label for every value it holds as
  // well (see above).
  // Throws std::runtime_error naming `where` when `volume` is no label map.
  static LabelTable presentLabels(const Volume& volume, const std::string& where);

  const std::vector<LabelStyle>& styles() const { return styles_; }
  const LabelStyle* find(std::uint32_t value) const;
  bool anyHighlighted() const;
  // How opaque `style` is drawn: 0 when hidden, else its opacity, times
  // `contextOpacity` for a label that is not highlighted while another is
  // (focus and context: the highlighted labels show through the others).
  float effectiveOpacity(const LabelStyle& style, float contextOpacity) const;
  std::uint32_t maxValue() const { return styles_.empty() ? 0 : styles_.back().value; }

 private:
  std::vector<LabelStyle> styles_;  // sorted by value, as the table
};

}  // namespace voxflow
