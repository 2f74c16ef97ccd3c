// The phantoms module: volumes with known geometry (a moving golf ball, a
// beating heart with its organs, a vessel tree), made in memory. It
// registers nothing of its own: VolumeSource (volume module) offers the
// phantoms as a source, and tests measure pictures against their geometry.
// It is a module so that a build or a listing shows where they come from.
#include "standard_modules.h"
#include "voxflow/plugin/module_registry.h"

namespace voxflow {
namespace {

void registerPhantoms(ModuleRegistry&) {}

}  // namespace

const ModuleEntry& phantomsModule() {
  static const ModuleEntry entry{kPluginAbiVersion, kCxxAbiTag, "phantoms",
                                 "golf ball, heart and vessel phantoms of known geometry", 1, nullptr,
                                 &registerPhantoms};
  return entry;
}

}  // namespace voxflow
