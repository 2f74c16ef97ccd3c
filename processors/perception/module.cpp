// The perception module: the paper's techniques. Motion in one still
// (EdgeDetect, DifferenceCompositor, MotionEdges, MotionLegend; §3) and depth
// in one still (DepthCrosshair, DepthLegend, SplitView; §4), and the body's
// silhouette for context (§5.1).
#include "perception/depth_crosshair/depth_crosshair.h"
#include "perception/depth_legend/depth_legend.h"
#include "perception/difference_compositor/difference_compositor.h"
#include "perception/edge_detect/edge_detect.h"
#include "perception/motion_edges/motion_edges.h"
#include "perception/motion_legend/motion_legend.h"
#include "perception/silhouette/silhouette.h"
#include "perception/split_view/split_view.h"
#include "perception/split_view_migration.h"
#include "standard_modules.h"
#include "voxflow/plugin/module_registry.h"
#include "voxflow/ports/crosshair_depths_port.h"

namespace voxflow {
namespace {

void registerPerception(ModuleRegistry& m) {
  m.addPortKind<CrosshairDepths>("the depths under the cross-hair, for its legend");
  m.addProcessor<EdgeDetect>();
  m.addProcessor<DifferenceCompositor>();
  m.addProcessor<MotionEdges>();
  m.addProcessor<MotionLegend>();
  m.addProcessor<DepthCrosshair>();
  m.addProcessor<DepthLegend>();
  m.addProcessor<SplitView>();
  m.addProcessor<Silhouette>();
  // Workspaces of format version 1 (Voxflow 0.1) count as version 0 of
  // every module: their split views fed by a RayCaster become self-contained.
  m.addMigration(0, splitViewOwnsItsSideRenderer);
}

const char* const kRequires[] = {"base", "volume", nullptr};

}  // namespace

const ModuleEntry& perceptionModule() {
  static const ModuleEntry entry{kPluginAbiVersion, kCxxAbiTag, "perception",
                                 "the paper's motion and depth techniques for still images", 1, kRequires,
                                 &registerPerception};
  return entry;
}

}  // namespace voxflow
