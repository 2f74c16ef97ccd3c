#pragma once
// @NAME@: tints an image: each pixel's colour multiplied by a colour, by
// an amount (0 leaves the image as it is). Alpha and depth pass through.
//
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
  voxflow::ImageInport in_{"image", "The image to tint"};
  voxflow::ImageOutport out_{"image", "The tinted image"};
  voxflow::ColorProperty tint_{"tint", "Tint", {1.0f, 0.6f, 0.2f, 1.0f}};
  voxflow::FloatProperty amount_{"amount", "Amount", 1.0f, 0.0f, 1.0f};
};

}  // namespace plugin
