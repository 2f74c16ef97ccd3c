#include "geometry/iso_surface_extractor/iso_surface_extractor.h"

#include <cmath>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

#include "geometry/iso_surface_extractor/surface_nets.h"

namespace voxflow {
namespace {

// One pass of a separable 3x3x3 box filter (clamped at the border).
void boxFilter(ScalarGrid& g) {
  std::vector<float> tmp(g.values.size());
  const glm::ivec3 n = g.dims;
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t stride = axis == 0 ? 1 : axis == 1 ? static_cast<std::size_t>(n.x)
                                                         : static_cast<std::size_t>(n.x) * n.y;
    for (int z = 0; z < n.z; ++z)
      for (int y = 0; y < n.y; ++y)
        for (int x = 0; x < n.x; ++x) {
          const int i = axis == 0 ? x : axis == 1 ? y : z;
          const std::size_t at = (static_cast<std::size_t>(z) * n.y + y) * n.x + x;
          const float lo = g.values[i > 0 ? at - stride : at];
          const float hi = g.values[i + 1 < n[axis] ? at + stride : at];
          tmp[at] = (lo + g.values[at] + hi) / 3.0f;
        }
    g.values.swap(tmp);
  }
}

}  // namespace

const ProcessorInfo IsoSurfaceExtractor::processorInfo{
    "IsoSurfaceExtractor", "Iso-Surface Extractor", "Geometry",
    "Extracts a triangle mesh from a volume at an iso value, or around the voxels of one label value of a "
    "segmented volume (surface nets), so that segmented organs become context geometry."};

IsoSurfaceExtractor::IsoSurfaceExtractor() : Processor(processorInfo) {
  addPort(volumeIn_);
  addPort(meshOut_);
  for (Property* p : std::initializer_list<Property*>{&mode_, &isoValue_, &label_, &labelTolerance_, &smoothing_,
                                                      &color_, &name_})
    addProperty(*p);
  mode_.document(
      "iso: the surface where the normalised value equals iso_value, the higher values inside; label: the boundary of "
      "the voxels whose stored value lies within label_tolerance of label (a segmented volume).");
  isoValue_.document(
      "The iso mode's level: the volume's data range mapped to [0,1], as the RayCaster's iso_value, so that mesh and "
      "ray-cast isosurface agree.",
      "fraction of the data range (0..1)");
  label_.document(
      "The label mode's value as stored in the volume (a segmentation's label number, a phantom tissue's intensity).",
      "stored value");
  labelTolerance_.document(
      "Label mode: voxels whose stored value lies at most this far from label belong to it (0.5 picks one integer "
      "label exactly).",
      "stored value");
  smoothing_.document(
      "Label mode: passes of a 3x3x3 box filter over the label's voxels before extraction, which round the voxel "
      "staircase off (and shrink thin parts); 0 none.",
      "passes");
  color_.document(
      "The surface's base colour (straight RGBA; its alpha is its opacity in a GeometryRenderer); changing it only "
      "recolours, nothing is extracted again.");
  name_.document(
      "The surface's part name, which a MeshWriter writes into the glTF file; changing it extracts nothing.");
}

std::string IsoSurfaceExtractor::extractionKey() const {
  nlohmann::json key{{"mode", mode_.get()}};
  if (mode_.is("iso")) {
    key["iso"] = isoValue_.get();
  } else {
    key["label"] = label_.get();
    key["tolerance"] = labelTolerance_.get();
    key["smoothing"] = smoothing_.get();
  }
  return key.dump();
}

IsoSurfaceExtractor::Settings IsoSurfaceExtractor::settings() const {
  return {mode_.is("iso"), isoValue_.get(), label_.get(), labelTolerance_.get(), smoothing_.get()};
}

std::shared_ptr<const MeshPart> IsoSurfaceExtractor::extract(const Volume& volume, const Settings& s,
                                                             BackgroundProgress* progress) {
  const glm::ivec3 dims = volume.dimensions();
  // The grid first (a tenth of the work), then the surface; on a thread the
  // progress is reported per slice, and a cancel ends the work there.
  auto report = [&](float f, const char* what) {
    if (progress) progress->report(f, what);
  };
  ScalarGrid grid;
  grid.dims = dims;
  grid.values.resize(volume.voxelCount());
  float level = 0.5f;
  std::size_t i = 0;
  for (int z = 0; z < dims.z; ++z) {
    report(0.1f * static_cast<float>(z) / static_cast<float>(dims.z), "sampling the volume");
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
        grid.values[i++] = s.iso ? volume.normalizedAt(x, y, z)
                                 : (std::abs(volume.valueAt(x, y, z) - s.label) <= s.tolerance ? 1.0f : 0.0f);
  }
  if (s.iso) level = s.isoValue;
  else
    for (int pass = 0; pass < s.smoothing; ++pass) boxFilter(grid);
  // Voxel centre i lies at model (i + 0.5) / dims.
  const glm::mat4 indexToModel =
      glm::scale(glm::translate(glm::mat4(1.0f), 0.5f / glm::vec3(dims)), 1.0f / glm::vec3(dims));
  int slice = 0;
  auto cancelled = [&] {
    report(0.1f + 0.9f * static_cast<float>(slice++) / static_cast<float>(dims.z), "extracting the surface");
    return false;  // a cancel throws from report()
  };
  return std::make_shared<const MeshPart>(extractSurfaceNets(grid, level, volume.modelToWorld() * indexToModel,
                                                             progress ? std::function<bool()>(cancelled) : nullptr));
}

void IsoSurfaceExtractor::dropUnfinishedWork() { surface_.cancel(); }

IsoSurfaceExtractor::~IsoSurfaceExtractor() = default;

void IsoSurfaceExtractor::process(EvaluationContext& ctx) {
  const std::shared_ptr<const Volume> volume = volumeIn_.data();
  if (!volume) throw std::runtime_error("no volume");
  const glm::ivec3 dims = volume->dimensions();
  if (dims.x < 2 || dims.y < 2 || dims.z < 2)
    throw std::runtime_error("the volume must be at least 2 voxels in each direction to have a surface");

  // A surface being extracted on a thread that is no longer what is asked
  // (other settings or another volume) is cancelled.
  const auto answer = surface_.get(
      ctx, {extractionKey(), volume},
      [&] {
        return Extraction::Work(
            [volume, s = settings()](BackgroundProgress* progress) { return extract(*volume, s, progress); });
      },
      "sampling the volume");
  if (!answer.result) {
    continueLater(answer.fraction, answer.what);
    return;
  }
  if (answer.fresh) ++extractions_;
  auto mesh = std::make_shared<Mesh>();
  MeshPart part = **answer.result;
  part.baseColor = color_.get();
  part.name = name_.get();
  mesh->parts().push_back(std::move(part));
  meshOut_.setData(std::move(mesh));
}

}  // namespace voxflow
