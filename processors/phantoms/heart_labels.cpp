#include "phantoms/heart_labels.h"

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

}  // namespace voxflow
