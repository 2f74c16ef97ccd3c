#include "labels/label_to_mesh/label_to_mesh.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>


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
  labelSettings_.document("Per-label changes, e.g. [{\"label\": \"body\", \"visible\": false}]: a hidden label gets no "
                          "mesh part, colour and opacity become its part's base colour (highlight is for the "
                          "renderers); label is the value or the name.");
  smoothing_.document("Gaussian sigma applied to each label's mask before its surface is extracted at half "
                      "occupancy: 0 gives blocky voxel faces, about 1 an organ-like surface that keeps the label's "
                      "volume.",
                      "voxels");
}

LabelToMesh::~LabelToMesh() = default;

void LabelToMesh::dropUnfinishedWork() { surfaces_.cancel(); }

void LabelToMesh::process(EvaluationContext& ctx) {
  const std::shared_ptr<const Volume> volume = volumeIn_.data();
  if (!volume) throw std::runtime_error("no volume");
  const std::string where = "LabelToMesh 'label_settings'";
  if (!volume->isLabelMap()) {
    labelSettings_.setAvailable(nullptr);  // no labels to list
    throw std::runtime_error("LabelToMesh: the volume is not a label map (no label table); "
                             "use an IsoSurfaceExtractor for intensities");
  }
  const float sigma = smoothing_.get();
  const auto answer = surfaces_.get(
      ctx, {nlohmann::json{{"smoothing", sigma}}.dump(), volume},
      [&] {
        return Extraction::Work([volume, sigma, where](BackgroundProgress* progress) {
          auto out = std::make_shared<Surfaces>();
          out->labels = LabelStyles::presentLabels(*volume, where);
          std::size_t done = 0;
          const std::size_t count = std::max<std::size_t>(out->labels.size(), 1);
          // Every label; the settings pick and recolour below. A cancel
          // throws from report().
          auto cancelled = [&] {
            if (progress) progress->report(static_cast<float>(done++) / static_cast<float>(count), "label surfaces");
            return false;
          };
          out->parts = labelSurfaces(*volume, out->labels, sigma, cancelled);
          return std::shared_ptr<const Surfaces>(std::move(out));
        });
      },
      "label surfaces");
  if (!answer.result) {
    continueLater(answer.fraction, answer.what);
    return;
  }
  if (answer.fresh) ++extractions_;
  const Surfaces& surfaces = **answer.result;
  // The table the surfaces were made for, kept alive by them.
  labelSettings_.setAvailable(std::shared_ptr<const LabelTable>(*answer.result, &surfaces.labels));
  meshOut_.setData(std::make_shared<Mesh>(labelMesh(surfaces.parts, LabelStyles(surfaces.labels, labelSettings_.get(), where))));
}

}  // namespace voxflow
