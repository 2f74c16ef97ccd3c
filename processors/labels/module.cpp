// The labels module: segmentations (label maps: volumes with a label table)
// rendered as what they are, categories with names and colours. A crisp
// label renderer for the RayCaster's world, a slice overlay for slice views
// and mosaics, smooth per-label surfaces (meshes for the geometry module's
// renderer and glTF writer), per-label statistics and a legend of the labels'
// names and colours (docs/segmentations.md).
#include "labels/label_legend/label_legend.h"
#include "labels/label_renderer/label_renderer.h"
#include "labels/label_slice_overlay/label_slice_overlay.h"
#include "labels/label_statistics/label_statistics.h"
#include "labels/label_to_mesh/label_to_mesh.h"
#include "standard_modules.h"
#include "voxflow/plugin/module_registry.h"

namespace voxflow {
namespace {

void registerLabels(ModuleRegistry& m) {
  m.addPortKind<LabelStatisticsTable>("voxel count, volume (mm^3) and bounding box per label");
  m.addProcessor<LabelRenderer>();
  m.addProcessor<LabelSliceOverlay>();
  m.addProcessor<LabelToMesh>();
  m.addProcessor<LabelStatistics>();
  m.addProcessor<LabelLegend>();
}

// LabelToMesh uses the geometry module's surface nets and mesh port, the
// renderer the volume module's ray set-up and slice layout, the legend the
// perception module's 2D drawing.
const char* const kRequires[] = {"base", "volume", "perception", "geometry", nullptr};

}  // namespace

const ModuleEntry& labelsModule() {
  static const ModuleEntry entry{kPluginAbiVersion, kCxxAbiTag, "labels",
                                 "label maps: crisp rendering, slice overlays, surfaces and statistics", 1, kRequires,
                                 &registerLabels};
  return entry;
}

}  // namespace voxflow
