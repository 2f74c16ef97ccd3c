#include "phantoms/heart.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

#include "phantoms/rasterize.h"

namespace voxflow {
namespace {

// One painted layer: a shape and the tissue it paints.
template <typename Shape>
void paint(std::uint8_t* grid, int n, const Shape& shape, std::uint8_t intensity) {
  const float perUnit = static_cast<float>(n);
  const float voxel = 1.0f / perUnit;
  phantom_raster::forEachVoxelNear(grid, n, shape.bounds(), [&](std::uint8_t& v, glm::vec3 p) {
    const float d = shape.signedDistance(p);
    if (d < voxel) phantom_raster::paintOver(v, intensity, phantom_raster::coverage(d, perUnit));
  });
}

}  // namespace

float HeartGeometry::contraction(int step) const {
  if (steps <= 1) return 0.0f;
  return 0.5f * (1.0f - std::cos(2.0f * std::numbers::pi_v<float> * step / steps));
}

Ellipsoid HeartGeometry::leftVentricleOuter(int step) const {
  return lvOuter.scaled(1.0f - outerContraction * contraction(step));
}
Ellipsoid HeartGeometry::leftVentricleInner(int step) const {
  return lvInner.scaled(1.0f - innerContraction * contraction(step));
}
Ellipsoid HeartGeometry::rightVentricleOuter(int step) const {
  return rvOuter.scaled(1.0f - outerContraction * contraction(step));
}
Ellipsoid HeartGeometry::rightVentricleInner(int step) const {
  return rvInner.scaled(1.0f - innerContraction * contraction(step));
}

std::vector<CylinderY> HeartGeometry::vertebrae() const {
  std::vector<CylinderY> out;
  const float period = vertebraHeight + discHeight;
  for (float bottom = 0.0f; bottom < 1.0f; bottom += period) {
    out.push_back({{spineXZ.x, bottom + 0.5f * vertebraHeight, spineXZ.y}, vertebraRadius, 0.5f * vertebraHeight});
  }
  return out;
}

std::vector<CylinderY> HeartGeometry::discs() const {
  std::vector<CylinderY> out;
  const float period = vertebraHeight + discHeight;
  for (float bottom = 0.0f; bottom < 1.0f; bottom += period) {
    // Discs are a little narrower than the vertebrae, as in a real spine.
    out.push_back({{spineXZ.x, bottom + vertebraHeight + 0.5f * discHeight, spineXZ.y},
                   0.9f * vertebraRadius, 0.5f * discHeight});
  }
  return out;
}

HeartTissue HeartGeometry::tissueAt(glm::vec3 p, int step) const {
  // Same order as makeHeart paints: the last shape containing p wins.
  HeartTissue t = HeartTissue::Background;
  if (body.signedDistance(p) < 0.0f) t = HeartTissue::Body;
  for (const auto& lung : lungs) {
    if (lung.signedDistance(p) < 0.0f) t = HeartTissue::Lung;
  }
  if (liver.signedDistance(p) < 0.0f) t = HeartTissue::Liver;
  for (const auto& v : vertebrae()) {
    if (v.signedDistance(p) < 0.0f) t = HeartTissue::Bone;
  }
  for (const auto& d : discs()) {
    if (d.signedDistance(p) < 0.0f) t = HeartTissue::Disc;
  }
  if (rightVentricleOuter(step).signedDistance(p) < 0.0f) t = HeartTissue::Myocardium;
  if (rightVentricleInner(step).signedDistance(p) < 0.0f) t = HeartTissue::Blood;
  if (leftVentricleOuter(step).signedDistance(p) < 0.0f) t = HeartTissue::Myocardium;
  if (leftVentricleInner(step).signedDistance(p) < 0.0f) t = HeartTissue::Blood;
  return t;
}

VolumeSequence makeHeart(int size, const HeartGeometry& g) {
  if (size < 8) throw std::invalid_argument("makeHeart: size " + std::to_string(size) + " is below 8");
  if (g.steps < 1) throw std::invalid_argument("makeHeart: needs at least one step");
  // The context does not move: paint it once and copy it into every step.
  std::vector<std::byte> context = phantom_raster::blankGrid(size);
  std::uint8_t* c = phantom_raster::cells(context);
  paint(c, size, g.body, g.intensity(HeartTissue::Body));
  for (const auto& lung : g.lungs) paint(c, size, lung, g.intensity(HeartTissue::Lung));
  paint(c, size, g.liver, g.intensity(HeartTissue::Liver));
  for (const auto& v : g.vertebrae()) paint(c, size, v, g.intensity(HeartTissue::Bone));
  for (const auto& d : g.discs()) paint(c, size, d, g.intensity(HeartTissue::Disc));

  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  const glm::vec3 spacing(g.worldSize / static_cast<float>(size));
  for (int t = 0; t < g.steps; ++t) {
    std::vector<std::byte> voxels = context;
    std::uint8_t* v = phantom_raster::cells(voxels);
    paint(v, size, g.rightVentricleOuter(t), g.intensity(HeartTissue::Myocardium));
    paint(v, size, g.rightVentricleInner(t), g.intensity(HeartTissue::Blood));
    paint(v, size, g.leftVentricleOuter(t), g.intensity(HeartTissue::Myocardium));
    paint(v, size, g.leftVentricleInner(t), g.intensity(HeartTissue::Blood));
    steps.push_back(std::make_shared<Volume>(glm::ivec3(size), VoxelType::UInt8, std::move(voxels), spacing));
    times.push_back(t * g.secondsPerStep);
  }
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

}  // namespace voxflow
