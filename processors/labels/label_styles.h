#pragma once
// How each label of a label map is drawn: its table entry (name, colour,
// visible) with the changes of a processor's `label_settings` property
// (voxflow/properties/label_settings_property.h, which parses and checks the
// list). Here the list meets the table: every entry must name a label the
// volume has, by value or by a name only one of its labels has, and no two
// entries the same label; anything else is an error naming the property and
// the entry, so a typo never leaves a label silently as it was.
//
// In a label map of several layers (overlapping segments) a label is known
// by its layer and value; an entry naming a value that two layers use must
// say "layer".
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
#include "voxflow/properties/label_settings_property.h"

namespace voxflow {

struct LabelStyle {
  std::uint32_t value = 0;
  int layer = 0;  // of a label map of several layers (label_table.h)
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
  // Throws std::runtime_error for settings that do not fit the table.
  LabelStyles(const LabelTable& table, const LabelSettings& settings, const std::string& where);

  // The table of a label map with a label for every value it holds as
  // well (see above).
  // Throws std::runtime_error naming `where` when `volume` is no label map.
  static LabelTable presentLabels(const Volume& volume, const std::string& where);

  const std::vector<LabelStyle>& styles() const { return styles_; }
  const LabelStyle* find(std::uint32_t value, int layer = 0) const;
  bool anyHighlighted() const;
  // How opaque `style` is drawn: 0 when hidden, else its opacity, times
  // `contextOpacity` for a label that is not highlighted while another is
  // (focus and context: the highlighted labels show through the others).
  float effectiveOpacity(const LabelStyle& style, float contextOpacity) const;
  // The largest value of any layer's labels.
  std::uint32_t maxValue() const;

 private:
  std::vector<LabelStyle> styles_;  // sorted by layer, then value, as the table
};

}  // namespace voxflow
