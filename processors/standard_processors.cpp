#include "standard_processors.h"

#include "canvas/canvas.h"
#include "voxflow/processor_registry.h"

namespace voxflow {
namespace {

void registerStandardProcessors(ProcessorRegistry& registry) {
  registry.add<Canvas>();
}

}  // namespace

const PluginEntry& standardProcessorsEntry() {
  static const PluginEntry entry{kPluginAbiVersion, kCxxAbiTag, "standard",
                                 "the processors that ship with Voxflow", &registerStandardProcessors};
  return entry;
}

}  // namespace voxflow
