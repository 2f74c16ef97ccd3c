// Registration of the data input, rendering and output processors.
#include "canvas/canvas.h"
#include "processor_groups.h"
#include "volume_source/volume_source.h"

namespace voxflow {

void registerRenderingProcessors(ProcessorRegistry& registry) {
  registry.add<VolumeSource>();
  registry.add<Canvas>();
}

}  // namespace voxflow
