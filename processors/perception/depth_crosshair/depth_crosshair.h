#pragma once
// DepthCrosshair: the depth-coded cross-hair cursor of the paper (section
// 4.1, Figs. 2 and 6 left). A horizontal and a vertical line through the
// cursor span the image; every pixel of them is coloured by the depth at
// that pixel; every other pixel is passed on unchanged, byte for byte
// (colour and depth). The depth image is passed on unchanged everywhere.
//
// Inports:  image (Image with depth)
// Outports: image (Image)              the input with the cross-hair drawn in
//           depths (CrosshairDepths)   what lies under the lines, for DepthLegend;
//                                      kept (nothing downstream of it re-runs)
//                                      when only `background`/`background_color` change
// Properties:
//   position          vec2, NORMALISED image coordinates in [0,1]^2, (0,0) the
//                     top-left corner, (1,1) the bottom-right: the cursor is in
//                     pixel (floor(x*width), floor(y*height)). Normalised so a
//                     workspace shows the same spot at any render size.
//                     Headless: --set crosshair.position=0.57,0.08 (the CLI
//                     reads "X,Y" as the JSON array [X, Y]; the cursor of
//                     workspaces/fig2-*.json). Pixel values such as 120,80
//                     are refused: "outside the range [0, 0] to [1, 1]".
//   thickness         int, line width in pixels (centred on the cursor pixel)
//   mapping           absolute | relative (see depth_mapping.h)
//   tolerance         float, relative mapping: depths closer than this
//                     (normalised) count as one distinct depth
//   spread            float 0..1, relative mapping: the part of its colour
//                     interval a distinct depth's own extent uses (0: one
//                     colour each; 1: the whole interval; default 0.5)
//   gradient          red-black | rainbow | custom; nearest = gradient start
//   custom_gradient   transfer function used as the colour ramp when
//                     gradient = custom (its alpha is ignored)
//   background        keep | mark: cross-hair pixels where nothing was hit
//                     (depth 1) stay as they are, or get background_color
//   background_color  colour of marked background pixels
//
// Events: a mouse move sets `position` (the cross-hair replaces the mouse
// cursor). A move with no button held is marked handled; presses, releases,
// drags (which move the cursor too) and the wheel travel on upstream to the
// camera. Only this processor and what is downstream of it re-run when the
// cursor moves: the renderer upstream stays valid.
#include "voxflow/ports/crosshair_depths_port.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"
#include "voxflow/properties/transfer_function_property.h"

namespace voxflow {

class DepthCrosshair : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  DepthCrosshair();

  // The pixel a normalised coordinate falls into (clamped to the image).
  static int pixelOf(float normalized, int extent);

  // (Sizes: the default of Processor::updateRequestedSizes asks the image
  // inport for the image outport's size; the depths outport sizes nothing.)

 protected:
  void process(EvaluationContext& ctx) override;
  void handleEvent(Event& event) override;

 private:
  ImageInport imageIn_{"image", "The image with depth to probe"};
  ImageOutport imageOut_{"image", "The image with the depth-coloured cross-hair"};
  CrosshairDepthsOutport depthsOut_{"depths", "The depths under the cross-hair, for a legend"};
  Vec2Property position_{"position", "Position (normalised)", {0.5f, 0.5f}, {0.0f, 0.0f}, {1.0f, 1.0f}};
  IntProperty thickness_{"thickness", "Thickness (pixels)", 3, 1, 64};
  OptionProperty mapping_{"mapping", "Mapping",
                          {{"absolute", "Absolute (same colour = same depth)"},
                           {"relative", "Relative (distinct depths under the cursor)"}},
                          "relative"};
  FloatProperty tolerance_{"tolerance", "Distinct-depth tolerance", 0.02f, 0.0f, 1.0f};
  FloatProperty spread_{"spread", "Spread inside an interval", 0.5f, 0.0f, 1.0f};
  OptionProperty gradient_{"gradient", "Gradient",
                           {{"red-black", "Red to black"},
                            {"rainbow", "Rainbow (red, green, yellow, blue)"},
                            {"custom", "Custom"}},
                           "red-black"};
  TransferFunctionProperty customGradient_{
      "custom_gradient", "Custom gradient",
      TransferFunction({TransferKey{0.0f, {1, 1, 1, 1}}, TransferKey{1.0f, {0, 0, 1, 1}}})};
  OptionProperty background_{"background", "Background pixels",
                             {{"keep", "Leave as they are"}, {"mark", "Mark with a colour"}}, "mark"};
  ColorProperty backgroundColor_{"background_color", "Background mark colour", {0.35f, 0.35f, 0.35f, 1.0f}};
  bool dragging_ = false;
};

}  // namespace voxflow
