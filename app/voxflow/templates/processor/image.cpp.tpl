#include "@SNAKE@.h"

namespace plugin {

const voxflow::ProcessorInfo @NAME@::processorInfo{
    "@NAME@", "@TITLE@", "Image Operation", "An image operation (scaffold example, to replace: multiplies the colour by a tint)."};

@NAME@::@NAME@() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(tint_);
  addProperty(amount_);
}

void @NAME@::process(voxflow::EvaluationContext&) {
  auto image = std::make_shared<voxflow::Image>(*in_.data());  // keeps size, depth and depth range
  // Colour is premultiplied; multiplying it by a factor keeps it so.
  const glm::vec3 factor = glm::mix(glm::vec3(1.0f), glm::vec3(tint_.get()), amount_.get());
  for (auto& c : image->colors()) c = glm::vec4(glm::vec3(c) * factor, c.a);
  out_.setData(std::move(image));
}

}  // namespace plugin
