#include "volume/clipping_plane/clipping_plane.h"

#include <stdexcept>

namespace voxflow {

const ProcessorInfo ClippingPlane::processorInfo{
    "ClippingPlane", "Clipping Plane", "Geometry",
    "One clipping plane (point and normal) shared by the RayCaster and the GeometryRenderer, so that the volume "
    "and the meshes are cut consistently."};

ClippingPlane::ClippingPlane() : Processor(processorInfo) {
  addPort(planeOut_);
  addProperty(enabled_);
  addProperty(point_);
  addProperty(normal_);
  enabled_.document(
      "Off: no plane is passed on, so the renderers draw uncut (a RayCaster falls back to its own clip properties).");
  point_.document("A point of the plane in world coordinates.", "mm");
  normal_.document(
      "The plane's normal in world coordinates (normalised here; its length does not matter): what lies on the side "
      "it points to is kept, the other side is cut away from the volume and the meshes alike. A zero normal is an "
      "error.");
}

void ClippingPlane::process(EvaluationContext&) {
  planeOut_.clearData();
  if (!enabled_.get()) return;
  if (glm::length(normal_.get()) < 1e-12f) throw std::runtime_error("the normal is zero: a plane needs a direction");
  planeOut_.setData(std::make_shared<const ClipPlane>(ClipPlane::throughPoint(point_.get(), normal_.get())));
}

}  // namespace voxflow
