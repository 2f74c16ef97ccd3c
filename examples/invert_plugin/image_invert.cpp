#include "invert_plugin/image_invert.h"

namespace example {

const voxflow::ProcessorInfo ImageInvert::processorInfo{
    "ImageInvert", "Image Invert", "Image Operation",
    "Inverts the colour of an image (example plugin); alpha and depth pass through."};

ImageInvert::ImageInvert() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(amount_);
}

void ImageInvert::process(voxflow::EvaluationContext&) {
  auto image = std::make_shared<voxflow::Image>(*in_.data());
  const float a = amount_.get();
  for (auto& c : image->colors()) c = glm::vec4(glm::mix(glm::vec3(c), glm::vec3(c.a) - glm::vec3(c), a), c.a);
  out_.setData(std::move(image));
}

}  // namespace example
