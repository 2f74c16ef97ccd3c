#include "canvas/canvas.h"

namespace voxflow {

const ProcessorInfo Canvas::processorInfo{
    "Canvas", "Canvas", "Output",
    "Shows an image; `voxflow render` writes it to <id>.png. Mouse events over it travel upstream.", true};

Canvas::Canvas() : Processor(processorInfo) {
  addPort(imageIn_);
  addProperty(size_);
}

void Canvas::process(EvaluationContext&) { image_ = imageIn_.data(); }

}  // namespace voxflow
