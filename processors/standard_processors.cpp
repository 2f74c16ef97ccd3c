#include "standard_processors.h"

#include "processor_groups.h"
#include "voxflow/composite.h"

namespace voxflow {
namespace {

void registerStandardProcessors(ProcessorRegistry& registry) {
  registerRenderingProcessors(registry);
  registerMotionProcessors(registry);
  registerDepthProcessors(registry);
  registry.add<Composite>();  // the generic composite (groups made in the editor)
}

}  // namespace

const PluginEntry& standardProcessorsEntry() {
  static const PluginEntry entry{kPluginAbiVersion, kCxxAbiTag, "standard",
                                 "the processors that ship with Voxflow", &registerStandardProcessors};
  return entry;
}

}  // namespace voxflow
