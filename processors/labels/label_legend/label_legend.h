#pragma once
// LabelLegend: the key of a label rendering or overlay, drawn over a copy
// of its image: a swatch in each label's colour and its name, one row per
// label, in a panel (the MotionLegend's look: DejaVu Sans through
// perception/draw).
//
// Inports:  image (Image), labels (Volume: the label map shown)
// Outport:  image (Image; depth passed through)
// Properties:
//   label_settings  per-label changes (label_settings_property.h): give it the
//                   renderer's (link them) so that a hidden label is left out
//                   and a recoloured one shows its colour
//   present_only    bool, default true: only the labels the volume holds
//                   (else every label of its table)
//   position        top_left | top_right | bottom_left | bottom_right
//                   (default top_right)
//   scale           text scale 1..4
//   title           text above the key (empty: none)
//   text_color, panel_color  straight RGBA
//
// Swatches are opaque in the label's colour whatever its opacity, so the
// key names the colour the picture uses.
#include <memory>

#include "voxflow/graph/processor.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/properties/string_property.h"
#include "labels/label_styles.h"

namespace voxflow {

class LabelLegend : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  LabelLegend();

  // The panel's rectangle in the last output (top-left x, y, width, height).
  glm::ivec4 panel() const { return panel_; }

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ImageInport imageIn_{"image", "The picture to annotate"};
  VolumeInport labelsIn_{"labels", "The label map the picture shows"};
  ImageOutport imageOut_{"image", "The picture with the key"};
  LabelSettingsProperty labelSettings_{"label_settings", "Label settings"};
  BoolProperty presentOnly_{"present_only", "Only labels present in the volume", true};
  OptionProperty position_{"position", "Position",
                           {{"top_left", "Top left"}, {"top_right", "Top right"},
                            {"bottom_left", "Bottom left"}, {"bottom_right", "Bottom right"}},
                           "top_right"};
  IntProperty scale_{"scale", "Text scale", 1, 1, 4};
  StringProperty title_{"title", "Title", ""};
  ColorProperty textColor_{"text_color", "Text colour", glm::vec4(0.95f, 0.95f, 0.95f, 1.0f)};
  ColorProperty panelColor_{"panel_color", "Panel colour", glm::vec4(0.0f, 0.0f, 0.0f, 0.6f)};

  std::weak_ptr<const Volume> presentVolume_;
  std::shared_ptr<const LabelTable> present_;
  std::vector<std::vector<std::uint32_t>> stored_;  // the values each layer of the volume holds
  glm::ivec4 panel_{0};
};

}  // namespace voxflow
