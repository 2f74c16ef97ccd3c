#pragma once
// MotionLegend: the key a static image needs (beyond the paper): which
// colour (and edge thickness) stands for which time offset, "t−3 … t+3",
// and/or which colours mark the current-only and succeeding-only pixels of
// a difference image. Drawn over a copy of the input with the shared 2D
// drawing (voxflow/draw) in DejaVu Sans.
//
// Its properties carry the same ids as those of MotionEdges and
// DifferenceCompositor, so workspaces link them one way (renderer ->
// legend) and the key always says what the image shows; a change that only
// concerns the legend re-runs the legend and what is downstream of it.
//
// Inport: image (Image).  Outport: image (Image; depth passed through).
// Properties:
//   enabled            bool (default true); off passes the image through
//   content            edges | difference | both
//   position           top_left | top_right | bottom_left | bottom_right
//   scale              text scale 1..4
//   title              text above the key (empty: none); "{t}" in it is
//                      replaced by `current` ("current step t = {t}")
//   current            the current time step, for the title (link it from
//                      MotionEdges.current or a TimeStepSelector's current)
//   step_from          current (default): the title shows `current` as set
//                      or linked | time: `current` follows the network's
//                      time (Network::timeProperties, what Play and the
//                      time slider drive) before every evaluation, so no
//                      link is needed; a link into `current` is overridden
//   preceding, succeeding, cold_ramp, warm_ramp, thickness,
//   thickness_falloff, falloff_succeeding      as in MotionEdges
//   current_color, succeeding_color, intersection_shows   as in DifferenceCompositor
//   text_color, panel_color                     straight RGBA
//
// Where the network's time comes from a series with clamped ends (a
// TimeStepSelector's or MotionEdges' boundary `clamp`), an offset past an
// end is labelled with the step the image shows there instead, e.g.
// "t+2: past the last step, shows step 7": the end step's edge is drawn
// again, and unlabelled it would read as motion that stopped.
#include <string>
#include <vector>

#include "perception/motion_colors.h"
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"
#include "voxflow/properties/string_property.h"
#include "voxflow/properties/transfer_function_property.h"

namespace voxflow {

class MotionLegend : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  MotionLegend();
  void updateDerived() override;

  // The legend panel's rectangle in the last output (top-left, size).
  glm::ivec4 lastPanel() const { return panel_; }
  // The labels of the last output's key, top to bottom.
  const std::vector<std::string>& lastLabels() const { return labels_; }

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ImageInport in_{"image", "The image to annotate"};
  ImageOutport out_{"image", "The image with the key"};
  BoolProperty enabled_{"enabled", "Show the legend", true};
  OptionProperty content_{"content", "Content",
                          {{"edges", "Time offsets (motion edges)"},
                           {"difference", "Current only / succeeding only"},
                           {"both", "Both"}},
                          "edges"};
  OptionProperty position_{"position", "Position",
                           {{"top_left", "Top left"}, {"top_right", "Top right"},
                            {"bottom_left", "Bottom left"}, {"bottom_right", "Bottom right"}},
                           "top_right"};
  IntProperty scale_{"scale", "Text scale", 1, 1, 4};
  IntProperty current_{"current", "Current step (for {t} in the title)", 0, 0, 4095};
  OptionProperty stepFrom_{"step_from", "Step shown",
                           {{"current", "The current property (set or linked)"},
                            {"time", "The network's time"}},
                           "current"};
  StringProperty title_{"title", "Title", ""};
  IntProperty preceding_{"preceding", "Preceding steps (N)", 3, 0, 16};
  IntProperty succeeding_{"succeeding", "Succeeding steps (M)", 3, 0, 16};
  TransferFunctionProperty coldRamp_{"cold_ramp", "Cold ramp (preceding)", motion::defaultColdRamp()};
  TransferFunctionProperty warmRamp_{"warm_ramp", "Warm ramp (succeeding)", motion::defaultWarmRamp()};
  FloatProperty thickness_{"thickness", "Edge thickness of t±1 (px)", 3.0f, 1.0f, 32.0f};
  FloatProperty falloff_{"thickness_falloff", "Thickness falloff per step", 0.7f, 0.1f, 1.0f};
  BoolProperty falloffSucceeding_{"falloff_succeeding", "Falloff for succeeding steps too", false};
  ColorProperty currentColor_{"current_color", "Current-only colour", glm::vec4(1, 0, 0, 1)};
  ColorProperty succeedingColor_{"succeeding_color", "Succeeding-only colour", glm::vec4(0, 1, 0, 1)};
  OptionProperty intersection_{"intersection_shows", "Intersection shows",
                               {{"current", "Current image"}, {"succeeding", "Succeeding image"}}, "current"};
  ColorProperty textColor_{"text_color", "Text colour", glm::vec4(1.0f)};
  ColorProperty panelColor_{"panel_color", "Panel colour", glm::vec4(0.0f, 0.0f, 0.0f, 0.6f)};
  glm::ivec4 panel_{0};
  std::vector<std::string> labels_;
};

}  // namespace voxflow
