// Registration of the depth-perception processors (paper section 4).
#include "depth_crosshair/depth_crosshair.h"
#include "depth_legend/depth_legend.h"
#include "processor_groups.h"
#include "split_view/split_view.h"

namespace voxflow {

void registerDepthProcessors(ProcessorRegistry& registry) {
  registry.add<DepthCrosshair>();
  registry.add<DepthLegend>();
  registry.add<SplitView>();
}

}  // namespace voxflow
