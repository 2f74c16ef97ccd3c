#include "phantoms/golf_ball.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "phantoms/rasterize.h"

namespace voxflow {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Where the pit spheres sit, in units of the ball radius: a pit of radius
// `radius` centred `distance` from the ball centre cuts a rim at
// dimpleAngularRadius and reaches dimpleDepth below the surface.
struct Pit {
  float distance;
  float radius;
};

Pit pitOf(const GolfBallGeometry& g) {
  const float c = 1.0f - std::cos(g.dimpleAngularRadius);
  const float d = g.dimpleDepth;
  // |u_rim - D u_pit|^2 = rp^2 with rp = h + d, D = 1 + h; solved for h.
  const float h = (d * d - 2.0f * c) / (2.0f * c - 2.0f * d);
  return {1.0f + h, h + d};
}

int ringCount(const GolfBallGeometry& g, int ring) {
  const float theta = (ring + 0.5f) * kPi / g.dimpleRings;
  return std::max(1, static_cast<int>(std::lround(2.0f * g.dimpleRings * std::sin(theta))));
}

glm::vec3 dimpleDirection(const GolfBallGeometry& g, int ring, int j, int count) {
  const float theta = (ring + 0.5f) * kPi / g.dimpleRings;
  const float phi = (j + 0.5f * (ring & 1)) * 2.0f * kPi / count;
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

}  // namespace

glm::vec3 GolfBallGeometry::centre(int step) const {
  if (steps <= 1) return start;
  return start + (end - start) * (static_cast<float>(step) / static_cast<float>(steps - 1));
}

glm::vec3 GolfBallGeometry::offsetPerStep() const {
  return steps <= 1 ? glm::vec3(0.0f) : (end - start) / static_cast<float>(steps - 1);
}

std::vector<glm::vec3> GolfBallGeometry::dimpleDirections(int step) const {
  std::vector<glm::vec3> out;
  const float spin = spinPerStep * step;
  for (int i = 0; i < dimpleRings; ++i) {
    const int n = ringCount(*this, i);
    for (int j = 0; j < n; ++j) {
      const glm::vec3 d = dimpleDirection(*this, i, j, n);
      out.emplace_back(d.x * std::cos(spin) - d.y * std::sin(spin),
                       d.x * std::sin(spin) + d.y * std::cos(spin), d.z);
    }
  }
  return out;
}

float GolfBallGeometry::signedDistance(glm::vec3 model, int step) const {
  glm::vec3 q = (model - centre(step)) / radius;  // in ball radii
  const float r = glm::length(q);
  const float sphere = r - 1.0f;
  if (r < 1e-6f) return sphere * radius;
  // Turn the point back by the spin instead of turning every dimple.
  const float spin = -spinPerStep * step;
  q = {q.x * std::cos(spin) - q.y * std::sin(spin), q.x * std::sin(spin) + q.y * std::cos(spin), q.z};
  // Only the dimples of the nearest rings and, on each, the nearest three
  // can be closest: 9 candidates instead of all ~100.
  const Pit pit = pitOf(*this);
  const float theta = std::acos(std::clamp(q.z / r, -1.0f, 1.0f));
  const float phi = std::atan2(q.y, q.x);
  const int ring0 = static_cast<int>(std::floor(theta * dimpleRings / kPi));
  float pitDistance = 1e30f;
  for (int i = ring0 - 1; i <= ring0 + 1; ++i) {
    if (i < 0 || i >= dimpleRings) continue;
    const float ringTheta = (i + 0.5f) * kPi / dimpleRings;
    const float st = std::sin(ringTheta), ct = std::cos(ringTheta);
    const int n = ringCount(*this, i);
    const float step = 2.0f * kPi / n;
    const float offset = 0.5f * (i & 1);
    const float phi0 = (std::round(phi / step - offset) + offset) * step;
    // The neighbours at phi0 -+ step by angle addition: two sin/cos pairs
    // per ring instead of one per candidate (this runs for every voxel of
    // the ball's surface layer).
    const float s0 = std::sin(phi0), c0 = std::cos(phi0);
    const float sd = std::sin(step), cd = std::cos(step);
    const float cs[3] = {c0 * cd + s0 * sd, c0, c0 * cd - s0 * sd};
    const float sn[3] = {s0 * cd - c0 * sd, s0, s0 * cd + c0 * sd};
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 c = pit.distance * glm::vec3(st * cs[k], st * sn[k], ct);
      pitDistance = std::min(pitDistance, glm::length(q - c) - pit.radius);
    }
  }
  return std::max(sphere, -pitDistance) * radius;  // sphere minus pits
}

VolumeSequence makeGolfBall(int size, const GolfBallGeometry& g) {
  if (size < 8) throw std::invalid_argument("makeGolfBall: size " + std::to_string(size) + " is below 8");
  if (g.steps < 1) throw std::invalid_argument("makeGolfBall: needs at least one step");
  const float perUnit = static_cast<float>(size);
  const float voxel = 1.0f / perUnit;
  const float pitLayer = g.dimpleDepth * g.radius + voxel;  // below it no pit reaches
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  for (int t = 0; t < g.steps; ++t) {
    std::vector<std::byte> voxels = phantom_raster::blankGrid(size);
    const glm::vec3 c = g.centre(t);
    const ModelBox box{c - g.radius, c + g.radius};
    phantom_raster::forEachVoxelNear(phantom_raster::cells(voxels), size, box, [&](std::uint8_t& v, glm::vec3 p) {
      const float sphere = glm::length(p - c) - g.radius;
      if (sphere > voxel) return;  // outside: stays 0
      const float sdf = sphere < -pitLayer ? sphere : g.signedDistance(p, t);
      v = phantom_raster::toByte(g.intensity * phantom_raster::coverage(sdf, perUnit));
    });
    steps.push_back(std::make_shared<Volume>(glm::ivec3(size), VoxelType::UInt8, std::move(voxels),
                                                   glm::vec3(g.worldSize / perUnit)));
    times.push_back(t * g.secondsPerStep);
  }
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

}  // namespace voxflow
