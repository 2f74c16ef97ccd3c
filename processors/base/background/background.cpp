#include "base/background/background.h"

#include "voxflow/image/premultiply.h"

namespace voxflow {

const ProcessorInfo Background::processorInfo{
    "Background", "Background", "Image Operation",
    "Puts an image over a plain colour or a vertical gradient (premultiplied over); the depth is the input's."};

Background::Background() : Processor(processorInfo) {
  addPort(imageIn_);
  addPort(imageOut_);
  addProperty(mode_);
  addProperty(color_);
  addProperty(color2_);
  mode_.document(
      "color: one plain colour behind the whole image; gradient: a vertical ramp from `color` in the top row to "
      "`color2` in the bottom row. Either way the input is put over it and keeps its depth.");
  color_.document(
      "The plain background, or the top row of the gradient (straight RGBA; an alpha below 1 leaves the background "
      "itself translucent where the input is empty).");
  color2_.document("The bottom row of the gradient (straight RGBA); rows between mix linearly. Unused in color mode.");
}

glm::vec4 Background::backgroundAt(int y, int height) const {
  glm::vec4 c = color_.get();
  if (mode_.is("gradient")) {
    const float t = height > 1 ? static_cast<float>(y) / static_cast<float>(height - 1) : 0.0f;
    c = glm::mix(color_.get(), color2_.get(), t);
  }
  return premultiply(c);
}

void Background::process(EvaluationContext&) {
  const std::shared_ptr<const Image> in = imageIn_.data();
  glm::ivec2 size = in ? in->size() : imageOut_.requestedSize();
  if (size.x <= 0 || size.y <= 0) size = {512, 512};
  auto out = std::make_shared<Image>(size.x, size.y);
  for (int y = 0; y < size.y; ++y) {
    const glm::vec4 bg = backgroundAt(y, size.y);
    for (int x = 0; x < size.x; ++x) {
      if (in) {
        const glm::vec4& c = in->color(x, y);
        out->color(x, y) = c + (1.0f - c.a) * bg;
        out->depth(x, y) = in->depth(x, y);
      } else {
        out->color(x, y) = bg;
      }
    }
  }
  if (in) out->setDepthRange(in->depthRange());
  imageOut_.setData(std::move(out));
}

}  // namespace voxflow
