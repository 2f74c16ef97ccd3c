// A plugin whose one factory makes nothing (returns null): `voxflow
// processors`, a workspace naming the type and the editor's list must say
// so, not dereference the null.
#include <memory>

#include "voxflow/graph/processor.h"
#include "voxflow/plugin/module.h"
#include "voxflow/plugin/module_registry.h"

namespace {

const voxflow::ProcessorInfo kNothingInfo{"MakesNothing", "Makes Nothing", "Test",
                                          "A type whose factory returns null."};

void registerNothing(voxflow::ModuleRegistry& registry) {
  registry.processors().add(kNothingInfo, []() -> std::unique_ptr<voxflow::Processor> { return nullptr; });
}

}  // namespace

VOXFLOW_MODULE("null-factory", 1, "one factory returns null", &registerNothing)
