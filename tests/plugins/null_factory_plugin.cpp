// A plugin whose one factory makes nothing (returns null): `voxflow
// processors`, a workspace naming the type and the editor's list must say
// so, not dereference the null.
#include <memory>

#include "voxflow/plugin.h"
#include "voxflow/processor.h"
#include "voxflow/processor_registry.h"

namespace {

const voxflow::ProcessorInfo kNothingInfo{"MakesNothing", "Makes Nothing", "Test",
                                          "A type whose factory returns null."};

void registerNothing(voxflow::ProcessorRegistry& registry) {
  registry.add(kNothingInfo, []() -> std::unique_ptr<voxflow::Processor> { return nullptr; });
}

}  // namespace

VOXFLOW_PLUGIN("null-factory", "one factory returns null", &registerNothing)
