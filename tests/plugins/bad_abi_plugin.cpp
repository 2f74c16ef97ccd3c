// A module that claims an ABI version this Voxflow does not have: the loader
// must refuse it before calling anything else in it.
#include <cstdlib>

#include "voxflow/plugin/module.h"

namespace {
void registerNothing(voxflow::ModuleRegistry&) { std::abort(); }  // must never be called
}  // namespace

extern "C" __attribute__((visibility("default"))) const voxflow::ModuleEntry* voxflow_module_entry() {
  static const voxflow::ModuleEntry entry{voxflow::kPluginAbiVersion + 41, voxflow::kCxxAbiTag, "bad-abi",
                                          "built for another ABI", 1, nullptr, &registerNothing};
  return &entry;
}
