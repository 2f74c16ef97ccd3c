#include "phantoms/vessels.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "phantoms/rasterize.h"
#include "phantoms/shapes.h"

namespace voxflow {
namespace {

Capsule tube(const VesselSegment& s) { return {s.start, s.end, s.radius}; }

bool joined(const std::vector<VesselSegment>& segs, int a, int b) {
  const auto& sa = segs[a];
  const auto& sb = segs[b];
  if (sa.parent == b || sb.parent == a || (sa.parent >= 0 && sa.parent == sb.parent)) return true;
  // Segments meeting at an end point (a root and its continuation).
  const auto near = [](glm::vec3 p, glm::vec3 q) { return glm::length(p - q) < 1e-4f; };
  return near(sa.start, sb.start) || near(sa.start, sb.end) || near(sa.end, sb.start) || near(sa.end, sb.end);
}

}  // namespace

std::vector<VesselSegment> defaultVesselTree() {
  return {
      {"trunk", {0.50f, 0.04f, 0.50f}, {0.50f, 0.30f, 0.50f}, 0.040f, -1},
      {"left root", {0.50f, 0.30f, 0.50f}, {0.30f, 0.45f, 0.76f}, 0.028f, 0},
      {"left", {0.30f, 0.45f, 0.76f}, {0.30f, 0.96f, 0.76f}, 0.024f, 1},
      {"middle root", {0.50f, 0.30f, 0.50f}, {0.50f, 0.48f, 0.50f}, 0.030f, 0},
      {"middle", {0.50f, 0.48f, 0.50f}, {0.50f, 0.96f, 0.50f}, 0.026f, 3},
      {"right root", {0.50f, 0.30f, 0.50f}, {0.70f, 0.45f, 0.24f}, 0.026f, 0},
      {"right", {0.70f, 0.45f, 0.24f}, {0.70f, 0.96f, 0.24f}, 0.022f, 5},
      {"front crossing", {0.30f, 0.58f, 0.76f}, {0.88f, 0.60f, 0.88f}, 0.016f, 2},
      {"back crossing", {0.70f, 0.82f, 0.24f}, {0.22f, 0.88f, 0.10f}, 0.014f, 6},
      {"middle twig", {0.50f, 0.76f, 0.50f}, {0.60f, 0.90f, 0.66f}, 0.012f, 4},
      {"low branch", {0.50f, 0.18f, 0.50f}, {0.28f, 0.10f, 0.62f}, 0.014f, 0},
  };
}

std::vector<VesselDepthProbe> VesselGeometry::depthProbes(float y) const {
  std::vector<VesselDepthProbe> out;
  for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
    const auto& s = segments[i];
    const float dy = s.end.y - s.start.y;
    if (std::fabs(dy) < 1e-6f) continue;  // runs along the row: no single crossing
    const float t = (y - s.start.y) / dy;
    if (t < 0.0f || t > 1.0f) continue;
    const glm::vec3 p = s.start + t * (s.end - s.start);
    out.push_back({i, {p.x, p.y}, p.z, s.radius});
  }
  // A vessel continuing its parent crosses the row once, not twice: keep one
  // of two probes at the same place (the joint lying exactly on the row).
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.frontXY.x < b.frontXY.x; });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const auto& a, const auto& b) {
                          return std::fabs(a.frontXY.x - b.frontXY.x) < 1e-4f && std::fabs(a.z - b.z) < 1e-4f;
                        }),
            out.end());
  return out;
}

std::vector<VesselOverlap> VesselGeometry::frontViewOverlaps() const {
  std::vector<VesselOverlap> out;
  const int n = static_cast<int>(segments.size());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (joined(segments, a, b)) continue;
      const auto& A = segments[a];
      const auto& B = segments[b];
      // Solve A.start + s (A.end-A.start) = B.start + t (B.end-B.start) in x-y.
      const glm::vec2 p(A.start), r = glm::vec2(A.end) - glm::vec2(A.start);
      const glm::vec2 q(B.start), u = glm::vec2(B.end) - glm::vec2(B.start);
      const float den = r.x * u.y - r.y * u.x;
      if (std::fabs(den) < 1e-9f) continue;  // parallel in projection
      const glm::vec2 w = q - p;
      const float s = (w.x * u.y - w.y * u.x) / den;
      const float t = (w.x * r.y - w.y * r.x) / den;
      if (s < 0.0f || s > 1.0f || t < 0.0f || t > 1.0f) continue;
      const float za = A.start.z + s * (A.end.z - A.start.z);
      const float zb = B.start.z + t * (B.end.z - B.start.z);
      VesselOverlap o;
      o.frontXY = p + s * r;
      o.front = za >= zb ? a : b;
      o.back = za >= zb ? b : a;
      o.frontZ = std::max(za, zb);
      o.backZ = std::min(za, zb);
      out.push_back(o);
    }
  }
  return out;
}

float VesselGeometry::signedDistance(glm::vec3 model) const {
  float d = 1e30f;
  for (const auto& s : segments) d = std::min(d, tube(s).signedDistance(model));
  return d;
}

VolumeSequence makeVessels(int size, const VesselGeometry& g) {
  if (size < 8) throw std::invalid_argument("makeVessels: size " + std::to_string(size) + " is below 8");
  std::vector<std::byte> voxels = phantom_raster::blankGrid(size);
  const float perUnit = static_cast<float>(size);
  const float voxel = 1.0f / perUnit;
  // Each tube paints only its own bounding box; max() makes the union, so
  // the result equals coverage of the tree's signed distance.
  for (const auto& s : g.segments) {
    const Capsule c = tube(s);
    phantom_raster::forEachVoxelNear(phantom_raster::cells(voxels), size, c.bounds(),
                                     [&](std::uint8_t& v, glm::vec3 p) {
                                       const float d = c.signedDistance(p);
                                       if (d < voxel) phantom_raster::paintMax(v, g.intensity, phantom_raster::coverage(d, perUnit));
                                     });
  }
  auto volume = std::make_shared<const Volume>(glm::ivec3(size), VoxelType::UInt8, std::move(voxels),
                                               glm::vec3(g.worldSize / perUnit));
  return VolumeSequence({volume}, {0.0});
}

}  // namespace voxflow
