// Registration of the time-varying / motion processors (paper section 3)
// and the image operators they are built from.
#include "compositor/compositor.h"
#include "difference_compositor/difference_compositor.h"
#include "edge_detect/edge_detect.h"
#include "image_mosaic/image_mosaic.h"
#include "motion_edges/motion_edges.h"
#include "motion_legend/motion_legend.h"
#include "processor_groups.h"
#include "slice_renderer/slice_renderer.h"
#include "time_step_selector/time_step_selector.h"

namespace voxflow {

void registerMotionProcessors(ProcessorRegistry& registry) {
  registry.add<TimeStepSelector>();
  registry.add<EdgeDetect>();
  registry.add<Compositor>();
  registry.add<DifferenceCompositor>();
  registry.add<SliceRenderer>();
  registry.add<ImageMosaic>();
  registry.add<MotionLegend>();
  registry.add<MotionEdges>();
}

}  // namespace voxflow
