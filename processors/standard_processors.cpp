#include "standard_processors.h"

#include "processor_groups.h"

namespace voxflow {
namespace {

void registerStandardProcessors(ProcessorRegistry& registry) {
  registerRenderingProcessors(registry);
  registerMotionProcessors(registry);
  registerDepthProcessors(registry);
  registerGeometryProcessors(registry);
}

}  // namespace

const PluginEntry& standardProcessorsEntry() {
  static const PluginEntry entry{kPluginAbiVersion, kCxxAbiTag, "standard",
                                 "the processors that ship with Voxflow", &registerStandardProcessors};
  return entry;
}

}  // namespace voxflow
