#include "labels/label_to_mesh/label_to_mesh.h"

#include <stdexcept>


namespace voxflow {

const ProcessorInfo LabelToMesh::processorInfo{
    "LabelToMesh", "Label To Mesh", "Geometry",
    "Makes smooth surfaces of all labels of a label map at once (Gaussian-smoothed masks, surface nets): one mesh "
    "part per label, in its colour and named after it, for the GeometryRenderer and glTF."};

LabelToMesh::LabelToMesh() : Processor(processorInfo) {
  addPort(volumeIn_);
  addPort(meshOut_);
  addProperty(smoothing_);
  addProperty(labelSettings_);
  labelSettings_.setDescription(
      "JSON list of per-label changes, e.g. [{\"label\": \"body\", \"visible\": false}]; keys: label (value or "
      "name), visible, opacity, color");
}

void LabelToMesh::process(EvaluationContext&) {
  const std::shared_ptr<const Volume> volume = volumeIn_.data();
  if (!volume) throw std::runtime_error("no volume");
  const std::string where = "LabelToMesh 'label_settings'";
  if (!volume->isLabelMap())
    throw std::runtime_error("LabelToMesh: the volume is not a label map (no label table); "
                             "use an IsoSurfaceExtractor for intensities");
  if (surfacesVolume_.lock() != volume || surfacesSmoothing_ != smoothing_.get()) {
    present_ = LabelStyles::presentLabels(*volume, where);
    // Every label; the settings pick and recolour below.
    surfaces_ = labelSurfaces(*volume, present_, smoothing_.get());
    surfacesVolume_ = volume;
    surfacesSmoothing_ = smoothing_.get();
    ++extractions_;
  }
  auto mesh = std::make_shared<Mesh>(labelMesh(surfaces_, LabelStyles(present_, labelSettings_.get(), where)));
  meshOut_.setData(std::move(mesh));
}

}  // namespace voxflow
