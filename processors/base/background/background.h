#pragma once
// Background: puts an image over a plain colour or a vertical gradient, the
// usual last step before a canvas ("RayCaster -> Background -> Canvas").
// Works on the CPU (images live in CPU memory), so it needs no GL context.
//
// Inports:
//   image (Image, optional)  premultiplied RGBA + depth; without it the
//                            output is the background alone
// Outports:
//   image (Image)            input over background (premultiplied "over":
//                            out = in + (1 - in.a) * bg), opaque wherever the
//                            background is. Depth and depthRange() are the
//                            input's, so depth stays 1 where only background
//                            shows; 1 everywhere without an input.
//                            Size: the input's; without an input the size the
//                            consumers ask for, 512x512 when nobody asks.
// Properties:
//   mode    option color | gradient, default color
//   color   color, default dark grey (0.12, 0.12, 0.13, 1): the plain
//           background, or the TOP of the gradient
//   color2  color, default (0.02, 0.02, 0.04, 1): the BOTTOM of the gradient
// Background colours with alpha < 1 are premultiplied before compositing.
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

class Background : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  Background();

  // The premultiplied background colour of row `y` of an image `height` rows high.
  glm::vec4 backgroundAt(int y, int height) const;

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ImageInport imageIn_{"image", "The image to put over the background (optional)", true};
  ImageOutport imageOut_{"image", "The image over the background"};
  OptionProperty mode_{"mode", "Mode", {{"color", "Colour"}, {"gradient", "Vertical gradient"}}, "color"};
  ColorProperty color_{"color", "Colour (gradient top)", glm::vec4(0.12f, 0.12f, 0.13f, 1.0f)};
  ColorProperty color2_{"color2", "Gradient bottom", glm::vec4(0.02f, 0.02f, 0.04f, 1.0f)};
};

}  // namespace voxflow
