// The plugin's entry point: the one symbol Voxflow looks up. It carries the
// plugin ABI number and compiler tag this file was compiled with, which the
// loader checks before it calls registerModule; the module's version (1)
// is what its migrations count from when its processors' properties change.
#include "@SNAKE@.h"
#include "voxflow/plugin/module.h"
#include "voxflow/plugin/module_registry.h"

namespace {

void registerModule(voxflow::ModuleRegistry& registry) { registry.addProcessor<plugin::@NAME@>(); }

}  // namespace

VOXFLOW_MODULE("@SNAKE@", 1, "@TITLE@", &registerModule)
