// The volume module: volumes into the network (files through the
// application's volume readers, phantoms, raw data), time steps out of a
// series, and the renderers of a volume (ray casting, slices, clipping).
#include "standard_modules.h"
#include "voxflow/plugin/module_registry.h"
#include "voxflow/ports/clip_plane_port.h"
#include "volume/clipping_plane/clipping_plane.h"
#include "volume/multichannel_raycaster/multichannel_raycaster.h"
#include "volume/raycaster/raycaster.h"
#include "volume/slice_renderer/slice_renderer.h"
#include "volume/time_step_selector/time_step_selector.h"
#include "volume/volume_source/volume_source.h"

namespace voxflow {
namespace {

void registerVolume(ModuleRegistry& m) {
  m.addPortKind<ClipPlane>("a plane that cuts volumes and meshes alike");
  // VolumeSource reads through the registry's readers, so that every
  // module's formats open in it; the registry outlives the processors.
  const VolumeReaderRegistry* readers = &m.volumeReaders();
  m.processors().add(VolumeSource::processorInfo, [readers] { return std::make_unique<VolumeSource>(readers); });
  m.addProcessor<TimeStepSelector>();
  m.addProcessor<RayCaster>();
  m.addProcessor<MultiChannelRayCaster>();
  m.addProcessor<SliceRenderer>();
  m.addProcessor<ClippingPlane>();
}

const char* const kRequires[] = {"base", "phantoms", nullptr};

}  // namespace

const ModuleEntry& volumeModule() {
  static const ModuleEntry entry{kPluginAbiVersion, kCxxAbiTag, "volume",
                                 "volume sources, time steps, ray casting, slices and clipping", 1, kRequires,
                                 &registerVolume};
  return entry;
}

}  // namespace voxflow
