// Registration of the data input, rendering and output processors.
#include "background/background.h"
#include "canvas/canvas.h"
#include "processor_groups.h"
#include "raycaster/raycaster.h"
#include "volume_source/volume_source.h"

namespace voxflow {

void registerRenderingProcessors(ProcessorRegistry& registry) {
  registry.add<VolumeSource>();
  registry.add<RayCaster>();
  registry.add<Background>();
  registry.add<Canvas>();
}

}  // namespace voxflow
