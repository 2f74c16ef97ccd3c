#include "phantoms/heart_labels.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "phantoms/rasterize.h"

namespace voxflow {
namespace {

// Sets the voxels whose centre lies inside `shape` to `tissue` (later calls
// over earlier ones, as makeHeart paints).
template <typename Shape>
void label(std::uint8_t* grid, int n, const Shape& shape, HeartTissue tissue) {
  const auto value = static_cast<std::uint8_t>(tissue);
  phantom_raster::forEachVoxelNear(grid, n, shape.bounds(), [&](std::uint8_t& v, glm::vec3 p) {
    if (shape.signedDistance(p) < 0.0f) v = value;
  });
}

Label tissue(HeartTissue t, const char* name, glm::vec3 rgb) {
  Label l;
  l.value = static_cast<std::uint32_t>(t);
  l.name = name;
  l.color = glm::vec4(rgb, 1.0f);
  return l;
}

}  // namespace

std::shared_ptr<const LabelTable> heartLabelTable() {
  // Colours in the spirit of anatomy atlases (Slicer's generic anatomy
  // colours: skin tan, lung pink, liver brown, bone ivory, blood red,
  // muscle dark red), distinct enough to tell apart side by side.
  static const auto table = std::make_shared<const LabelTable>(std::vector<Label>{
      tissue(HeartTissue::Body, "body", {0.694f, 0.478f, 0.396f}),
      tissue(HeartTissue::Lung, "lung", {0.773f, 0.643f, 0.769f}),
      tissue(HeartTissue::Liver, "liver", {0.867f, 0.510f, 0.396f}),
      tissue(HeartTissue::Bone, "bone", {0.945f, 0.839f, 0.569f}),
      tissue(HeartTissue::Disc, "intervertebral disc", {0.565f, 0.933f, 0.565f}),
      tissue(HeartTissue::Blood, "blood", {0.847f, 0.118f, 0.118f}),
      tissue(HeartTissue::Myocardium, "myocardium", {0.502f, 0.682f, 0.902f}),
  });
  return table;  // immutable, shared by every label map made here
}

VolumeSequence makeHeartLabels(int size, const HeartGeometry& g) {
  if (size < 8) throw std::invalid_argument("makeHeartLabels: size " + std::to_string(size) + " is below 8");
  if (g.steps < 1) throw std::invalid_argument("makeHeartLabels: needs at least one step");
  std::vector<std::byte> context = phantom_raster::blankGrid(size);
  std::uint8_t* c = phantom_raster::cells(context);
  label(c, size, g.body, HeartTissue::Body);
  for (const auto& lung : g.lungs) label(c, size, lung, HeartTissue::Lung);
  label(c, size, g.liver, HeartTissue::Liver);
  for (const auto& v : g.vertebrae()) label(c, size, v, HeartTissue::Bone);
  for (const auto& d : g.discs()) label(c, size, d, HeartTissue::Disc);

  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  const glm::vec3 spacing(g.worldSize / static_cast<float>(size));
  for (int t = 0; t < g.steps; ++t) {
    std::vector<std::byte> voxels = context;
    std::uint8_t* v = phantom_raster::cells(voxels);
    label(v, size, g.rightVentricleOuter(t), HeartTissue::Myocardium);
    label(v, size, g.rightVentricleInner(t), HeartTissue::Blood);
    label(v, size, g.leftVentricleOuter(t), HeartTissue::Myocardium);
    label(v, size, g.leftVentricleInner(t), HeartTissue::Blood);
    auto volume = std::make_shared<Volume>(glm::ivec3(size), VoxelType::UInt8, std::move(voxels), spacing);
    volume->setLabels(heartLabelTable());
    steps.push_back(std::move(volume));
    times.push_back(t * g.secondsPerStep);
  }
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

std::shared_ptr<const LabelTable> heartInfarctLabelTable() {
  static const auto table = [] {
    std::vector<Label> labels = heartLabelTable()->labels();
    Label infarct;
    infarct.value = 1;  // the first segment of its layer, as Slicer numbers them
    infarct.layer = 1;
    infarct.name = "infarct";
    infarct.color = {0.98f, 0.85f, 0.1f, 1.0f};
    labels.push_back(infarct);
    return std::make_shared<const LabelTable>(std::move(labels));
  }();
  return table;
}

VolumeSequence makeHeartInfarctLabels(int size, const HeartGeometry& g) {
  const VolumeSequence tissues = makeHeartLabels(size, g);
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  for (std::size_t t = 0; t < tissues.size(); ++t) {
    const Volume& one = *tissues.step(t);
    const Ellipsoid outer = g.leftVentricleOuter(static_cast<int>(t));
    // Two interleaved layers: tissue, then the infarct where the tissue is
    // the left ventricle's myocardium in its lateral wall (voxel centres as
    // the tissues are painted, phantom_raster::forEachVoxelNear).
    const std::uint8_t* tissue = reinterpret_cast<const std::uint8_t*>(one.bytes().data());
    const float inv = 1.0f / static_cast<float>(size);
    std::vector<std::byte> voxels(2 * one.voxelCount());
    std::size_t i = 0;
    for (int z = 0; z < size; ++z)
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x, ++i) {
          const glm::vec3 p((x + 0.5f) * inv, (y + 0.5f) * inv, (z + 0.5f) * inv);
          const glm::vec3 q = p - outer.centre;
          const bool infarct = tissue[i] == static_cast<std::uint8_t>(HeartTissue::Myocardium) &&
                               outer.signedDistance(p) < 0.0f && q.x > 0.45f * outer.radii.x &&
                               std::abs(q.y) < 0.6f * outer.radii.y;
          voxels[2 * i] = static_cast<std::byte>(tissue[i]);
          voxels[2 * i + 1] = static_cast<std::byte>(infarct ? 1 : 0);
        }
    auto volume = std::make_shared<Volume>(one.dimensions(), VoxelType::UInt8, 2, std::move(voxels), one.spacing());
    volume->setModelToWorld(one.modelToWorld());
    volume->setLabels(heartInfarctLabelTable());
    steps.push_back(std::move(volume));
    times.push_back(tissues.time(t));
  }
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

}  // namespace voxflow
