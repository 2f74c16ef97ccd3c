// The module's entry point: the one symbol Voxflow looks up. Its
// registration adds the reader; every part of Voxflow that opens volumes
// (VolumeSource, `voxflow info` and `formats`, the editor's file dialog,
// Python) then reads @EXT@ files through it.
#include "@SNAKE@.h"
#include "voxflow/plugin/module.h"
#include "voxflow/plugin/module_registry.h"

namespace {

void registerModule(voxflow::ModuleRegistry& registry) {
  registry.addVolumeReader(std::make_unique<reader::@NAME@>());
}

}  // namespace

VOXFLOW_MODULE("@SNAKE@", 1, "@TITLE@: reads @EXT@ volume files", &registerModule)
