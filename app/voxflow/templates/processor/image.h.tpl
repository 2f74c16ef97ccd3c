#pragma once
// @NAME@: an image operation (image in, image out), scaffolded by
// `voxflow new-processor --kind image`. It starts as a working example to
// replace: it tints the image (each pixel's colour multiplied by a colour,
// by an amount; 0 leaves it as it is; alpha and depth pass through).
// Rewrite this comment, the description in @SNAKE@.cpp, the ports, the
// properties and process() to say and do what @NAME@ does.
//
// As scaffolded (the example):
// Inports:    image (Image)
// Outports:   image (Image)
// Properties: tint   (colour, straight RGBA; default orange)
//             amount (float 0..1; default 1)
// Re-runs when the input or a property changes.
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace plugin {

class @NAME@ : public voxflow::Processor {
 public:
  static const voxflow::ProcessorInfo processorInfo;
  @NAME@();

 protected:
  void process(voxflow::EvaluationContext& ctx) override;

 private:
  voxflow::ImageInport in_{"image", "The input image"};
  voxflow::ImageOutport out_{"image", "The result (example: the tinted image)"};
  voxflow::ColorProperty tint_{"tint", "Tint", {1.0f, 0.6f, 0.2f, 1.0f}};
  voxflow::FloatProperty amount_{"amount", "Amount", 1.0f, 0.0f, 1.0f};
};

}  // namespace plugin
