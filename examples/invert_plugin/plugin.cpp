// The plugin's entry point: the one symbol Voxflow looks up.
#include "invert_plugin/image_invert.h"
#include "voxflow/plugin/module.h"
#include "voxflow/plugin/module_registry.h"

namespace {

void registerProcessors(voxflow::ModuleRegistry& registry) { registry.addProcessor<example::ImageInvert>(); }

}  // namespace

VOXFLOW_MODULE("example", 1, "an example plugin with one image processor", &registerProcessors)
