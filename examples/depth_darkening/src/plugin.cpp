// The plugin's entry point.
#include "depth_darkening.h"
#include "voxflow/plugin.h"
#include "voxflow/processor_registry.h"

namespace {
void registerProcessors(voxflow::ProcessorRegistry& registry) { registry.add<depth_darkening::DepthDarkening>(); }
}  // namespace

VOXFLOW_PLUGIN("depth-darkening", "unsharp masking of the depth buffer (Luft et al. 2006)", &registerProcessors)
