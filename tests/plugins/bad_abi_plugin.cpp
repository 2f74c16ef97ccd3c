// A plugin that claims an ABI version this Voxflow does not have: the loader
// must refuse it before calling anything else in it.
#include <cstdlib>

#include "voxflow/plugin.h"

namespace {
void registerNothing(voxflow::ProcessorRegistry&) { std::abort(); }  // must never be called
}  // namespace

extern "C" __attribute__((visibility("default"))) const voxflow::PluginEntry* voxflow_plugin_entry() {
  static const voxflow::PluginEntry entry{voxflow::kPluginAbiVersion + 41, voxflow::kCxxAbiTag, "bad-abi",
                                          "built for another ABI", &registerNothing};
  return &entry;
}
