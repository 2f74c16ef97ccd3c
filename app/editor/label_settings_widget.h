#pragma once
// The property panel's widget for per-label settings
// (voxflow/properties/label_settings_property.h): one row per label the
// processor's input has, with a colour swatch (click: a colour picker that
// sets the label's colour), its name and value, a visibility box and an
// opacity slider; Show all / Hide all beside the property's name. Before any
// label map has arrived it says so, and lists what the settings hold.
// Right-click a label's name to give it back its table entry. Entries that
// name no label of the volume (a typo in a file) are listed under the rows,
// each with Remove, since the processor refuses them.
//
// Every change goes through LabelSettings::edited and Property::set, so it is
// one undoable edit like any other property's, and the list keeps only what
// differs from the table.
//
// Named widgets (UiTargets), for scripts and real input tests: with PATH the
// property's "PROC.PROP" and V a label's value,
//   label-color:PATH:V, label-name:PATH:V, label-visible:PATH:V,
//   label-opacity:PATH:V, label-show-all:PATH, label-hide-all:PATH.
#include <string>

#include "voxflow/properties/label_settings_property.h"

namespace voxflow::editor {

class LabelSettingsWidget {
 public:
  // Draws the buttons on the current line (the property's label row), then
  // the rows below it. `hasInput`: whether the processor has its input (else
  // the labels it last saw are not shown as if current). Returns true when
  // the property was changed this frame.
  bool draw(LabelSettingsProperty& property, const std::string& path, bool hasInput);
};

}  // namespace voxflow::editor
