#pragma once
// ImageInvert (example plugin): inverts the colour of an image, keeping
// alpha and depth. Shows everything a plugin processor needs: static info,
// ports and properties declared in the constructor, work in process().
//
// Inports:  image (Image)
// Outports: image (Image)
// Properties: amount (float 0..1: 0 leaves the image, 1 inverts fully)
#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace example {

class ImageInvert : public voxflow::Processor {
 public:
  static const voxflow::ProcessorInfo processorInfo;
  ImageInvert();

 protected:
  void process(voxflow::EvaluationContext& ctx) override;

 private:
  voxflow::ImageInport in_{"image", "The image to invert"};
  voxflow::ImageOutport out_{"image", "The inverted image"};
  voxflow::FloatProperty amount_{"amount", "Amount", 1.0f, 0.0f, 1.0f};
};

}  // namespace example
