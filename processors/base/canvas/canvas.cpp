#include "base/canvas/canvas.h"

namespace voxflow {

const ProcessorInfo Canvas::processorInfo{
    "Canvas", "Canvas", "Output",
    "Shows an image; `voxflow render` writes it to <id>.png. Mouse events over it travel upstream.", true};

Canvas::Canvas() : Processor(processorInfo) {
  addPort(imageIn_);
  addProperty(size_);
}

// Nothing to compute: the image is read from the inport when shown. Running
// at all matters: it records that the canvas saw its input (run counters).
void Canvas::process(EvaluationContext&) {}

}  // namespace voxflow
