#pragma once
// Canvas: the sink that shows an image. `voxflow render` writes each
// canvas's image to <id>.png; the editor shows it in a panel. Its size is
// the render size it asks of everything upstream; mouse events over it
// enter the network here and travel upstream.
//
// Inports:  image (Image)
// Properties: size (ivec2, pixels; up to kMaxImageSide, and what the GL
//             allows is checked where a context exists: image_size_limit.h)
#include "voxflow/data/image_size_limit.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

class Canvas : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  Canvas();

  // The image on the inport now, or null (upstream not ready or failed).
  std::shared_ptr<const Image> image() const { return imageIn_.data(); }
  glm::ivec2 size() const { return size_.get(); }
  void setSize(glm::ivec2 size) { size_.set(size); }

  // While the editor's mouse drags, images are asked `factor` times smaller
  // on each side (interaction coarseness; never saved, 1 in `voxflow render`).
  void setInteractionCoarseness(int factor) { coarseness_ = factor < 1 ? 1 : factor; }
  int interactionCoarseness() const { return coarseness_; }
  glm::ivec2 requestedSize() const { return (size_.get() + coarseness_ - 1) / coarseness_; }

  void updateRequestedSizes() override { imageIn_.setRequestedSize(requestedSize()); }

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ImageInport imageIn_{"image", "The image to show"};
  IVec2Property size_{"size", "Size", {512, 512}, {1, 1}, {kMaxImageSide, kMaxImageSide}};
  int coarseness_ = 1;
};

}  // namespace voxflow
