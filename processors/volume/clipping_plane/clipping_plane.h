#pragma once
// ClippingPlane: one plane shared by every renderer connected to it, so that
// the volume (RayCaster) and the meshes (GeometryRenderer) are cut
// consistently, as the heart of the paper's Fig. 5.
//
// Outports:
//   plane (ClipPlane)  the plane through `point` with `normal`; what lies on
//                      the side the normal points to is kept. Empty while
//                      `enabled` is off: the renderers then draw uncut (the
//                      RayCaster falls back to its own clip properties).
// Properties:
//   enabled  bool, default true
//   point    vec3 (world, mm), default the origin
//   normal   vec3 (world), default (1, 0, 0); normalised here (a zero
//            normal is the error status)
//
// Each change re-runs only this processor and the renderers downstream
// (they re-render; the volume is not uploaded again). Dragging the plane
// with the mouse belongs to the editor (not yet).
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/clip_plane_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

class ClippingPlane : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  ClippingPlane();

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ClipPlaneOutport planeOut_{"plane", "The plane (keeps the side the normal points to)"};
  BoolProperty enabled_{"enabled", "Enabled", true};
  Vec3Property point_{"point", "Point (mm)", {0.0f, 0.0f, 0.0f}, {-1e6f, -1e6f, -1e6f}, {1e6f, 1e6f, 1e6f}};
  Vec3Property normal_{"normal", "Normal", {1.0f, 0.0f, 0.0f}, {-1e6f, -1e6f, -1e6f}, {1e6f, 1e6f, 1e6f}};
};

}  // namespace voxflow
