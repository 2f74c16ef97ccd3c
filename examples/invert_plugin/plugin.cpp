// The plugin's entry point: the one symbol Voxflow looks up.
#include "invert_plugin/image_invert.h"
#include "voxflow/plugin.h"
#include "voxflow/processor_registry.h"

namespace {

void registerProcessors(voxflow::ProcessorRegistry& registry) { registry.add<example::ImageInvert>(); }

}  // namespace

VOXFLOW_PLUGIN("example", "an example plugin with one image processor", &registerProcessors)
