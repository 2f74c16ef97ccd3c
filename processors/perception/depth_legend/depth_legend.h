#pragma once
// DepthLegend: the colour key of a DepthCrosshair, drawn over its image, so
// that a printout carries the numbers (beyond the paper). It lists the
// distinct depths under the current cross-hair, nearest first, each with its
// colour ramp and its distance from the viewer in the volume's units
// (Image::worldDepth, mm), says under the relative mapping that the colours
// hold for this cursor position only, and can plot the depth profile along
// the horizontal line (x = image column, down = farther; points in the
// cross-hair's colours), or along the vertical one.
//
// It reads the cross-hair's own result (CrosshairDepths) rather than
// recomputing it, so key and cross-hair cannot disagree. Keep it a separate
// processor: with `enabled` off (or without it) the cross-hair image is
// exactly the input outside the lines.
//
// Inports:  image (Image)             usually DepthCrosshair.image
//           depths (CrosshairDepths)  DepthCrosshair.depths
// Outports: image (Image)             the image with the legend panel
// Properties:
//   enabled        draw the legend (off: the input image is passed on as is)
//   corner         top-left | top-right | bottom-left | bottom-right
//   text_scale     1..4 (13 px text at 1)
//   profile        off | row | column: plot the depth along the horizontal
//                  line (x = image column) or the vertical one (x = image row)
//   max_bands      at most this many depths listed (the rest are counted)
//   panel_opacity  opacity of the dark panel behind the legend
#include "voxflow/ports/crosshair_depths_port.h"
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

class DepthLegend : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  DepthLegend();

  // The text lines of the legend (what process() draws), for tests.
  static std::vector<std::string> textLines(const CrosshairDepths& depths, int maxBands);

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ImageInport imageIn_{"image", "The image to draw the legend on"};
  CrosshairDepthsInport depthsIn_{"depths", "What a DepthCrosshair found under its lines"};
  ImageOutport imageOut_{"image", "The image with the legend"};
  BoolProperty enabled_{"enabled", "Show the legend", true};
  OptionProperty corner_{"corner", "Corner",
                         {{"top-left", "Top left"},
                          {"top-right", "Top right"},
                          {"bottom-left", "Bottom left"},
                          {"bottom-right", "Bottom right"}},
                         "top-left"};
  IntProperty textScale_{"text_scale", "Text scale", 1, 1, 4};
  OptionProperty profile_{"profile", "Depth profile",
                          {{"off", "Off"}, {"row", "Along the horizontal line"}, {"column", "Along the vertical line"}},
                          "row"};
  IntProperty maxBands_{"max_bands", "Most depths listed", 8, 1, 64};
  FloatProperty panelOpacity_{"panel_opacity", "Panel opacity", 0.75f, 0.0f, 1.0f};
};

// "366.1 mm" or "366.1 - 369.0 mm" (one decimal; a range narrower than
// 0.05 mm is one value).
std::string formatDepthRange(float nearestMm, float farthestMm);

}  // namespace voxflow
