// A plugin whose plugin ABI number is right but whose compiler ABI tag is
// not (as if built by an incompatible compiler): refused before its
// register function is called.
#include <cstdlib>

#include "voxflow/plugin/module.h"

namespace {
void registerNothing(voxflow::ModuleRegistry&) { std::abort(); }  // must never be called
}  // namespace

extern "C" __attribute__((visibility("default"))) const voxflow::ModuleEntry* voxflow_module_entry() {
  static const voxflow::ModuleEntry entry{voxflow::kPluginAbiVersion, voxflow::kCxxAbiTag + 7, "bad-compiler",
                                          "built by another compiler", 1, nullptr, &registerNothing};
  return &entry;
}
