#include "base/canvas/canvas.h"

namespace voxflow {

const ProcessorInfo Canvas::processorInfo{
    "Canvas", "Canvas", "Output",
    "Shows an image; `voxflow render` writes it to <id>.png. Mouse events over it travel upstream.", true};

Canvas::Canvas() : Processor(processorInfo) {
  addPort(imageIn_);
  addProperty(size_);
  size_.document(
      "Width and height of the picture: what the canvas asks of everything upstream (renderers draw at this size) "
      "and the size of the <id>.png that `voxflow render` writes.",
      "px");
}

// Nothing to compute: the image is read from the inport when shown. Running
// at all matters: it records that the canvas saw its input (run counters).
void Canvas::process(EvaluationContext&) {}

}  // namespace voxflow
