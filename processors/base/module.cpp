// The base module: what every picture needs (the canvas, backgrounds,
// compositing of images and mosaics), the generic composite the editor
// groups into, and the port kinds of the engine's own data types.
#include "base/background/background.h"
#include "base/canvas/canvas.h"
#include "base/compositor/compositor.h"
#include "base/image_mosaic/image_mosaic.h"
#include "standard_modules.h"
#include "voxflow/composite/composite.h"
#include "voxflow/plugin/module_registry.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/ports/volume_sequence_port.h"

namespace voxflow {
namespace {

void registerBase(ModuleRegistry& m) {
  m.addPortKind<Image>("colour (premultiplied RGBA) and first-hit depth");
  m.addPortKind<Volume>("one 3D grid of voxels with its placement in patient mm");
  m.addPortKind<VolumeSequence>("the time steps of a 4D series");
  m.addProcessor<Canvas>();
  m.addProcessor<Background>();
  m.addProcessor<Compositor>();
  m.addProcessor<ImageMosaic>();
  m.addProcessor<Composite>();
}

}  // namespace

const ModuleEntry& baseModule() {
  static const ModuleEntry entry{kPluginAbiVersion, kCxxAbiTag, "base",
                                 "canvas, backgrounds, image compositing and mosaics, composites", 1, nullptr,
                                 &registerBase};
  return entry;
}

}  // namespace voxflow
