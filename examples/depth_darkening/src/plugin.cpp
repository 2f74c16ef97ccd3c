// The plugin's entry point.
#include "depth_darkening.h"
#include "voxflow/plugin/module.h"
#include "voxflow/plugin/module_registry.h"

namespace {
void registerProcessors(voxflow::ModuleRegistry& registry) { registry.addProcessor<depth_darkening::DepthDarkening>(); }
}  // namespace

VOXFLOW_MODULE("depth-darkening", 1, "unsharp masking of the depth buffer (Luft et al. 2006)", &registerProcessors)
