// A plugin whose plugin ABI number is right but whose compiler ABI tag is
// not (as if built by an incompatible compiler): refused before its
// register function is called.
#include <cstdlib>

#include "voxflow/plugin.h"

namespace {
void registerNothing(voxflow::ProcessorRegistry&) { std::abort(); }  // must never be called
}  // namespace

extern "C" __attribute__((visibility("default"))) const voxflow::PluginEntry* voxflow_plugin_entry() {
  static const voxflow::PluginEntry entry{voxflow::kPluginAbiVersion, voxflow::kCxxAbiTag + 7, "bad-compiler",
                                          "built by another compiler", &registerNothing};
  return &entry;
}
