// The vessel tree phantom: bright centre lines, three vessels at known,
// distinct depths along the cross-hair row, and overlaps in the front view
// (looking along -z: larger z is nearer) where the nearer vessel is hit first.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "phantoms/vessels.h"

namespace voxflow {
namespace {

constexpr int kSize = 128;

double sample(const Volume& v, glm::vec3 p) {
  const glm::ivec3 d = v.dimensions();
  const glm::ivec3 i = glm::clamp(glm::ivec3(glm::floor(p * glm::vec3(d))), glm::ivec3(0), d - 1);
  return v.valueAt(i.x, i.y, i.z);
}

// A ray of the front view at image position (x, y), from the eye at +z
// towards -z: the model z of the first voxel brighter than half the vessel
// intensity, or -1 when the ray hits nothing.
float firstHitZ(const Volume& v, glm::vec2 xy, double threshold) {
  const int n = v.dimensions().z;
  const glm::ivec2 i = glm::clamp(glm::ivec2(glm::floor(xy * float(n))), glm::ivec2(0), glm::ivec2(n - 1));
  for (int z = n - 1; z >= 0; --z) {
    if (v.valueAt(i.x, i.y, z) >= threshold) return (z + 0.5f) / n;
  }
  return -1.0f;
}

class Vessels : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { seq_ = new VolumeSequence(makeVessels(kSize)); }
  static void TearDownTestSuite() { delete seq_; }
  static const Volume& vol() { return *seq_->step(0); }
  static inline VolumeSequence* seq_ = nullptr;
  VesselGeometry g;
};

TEST_F(Vessels, OneUint8StepBrightOnDark) {
  ASSERT_EQ(seq_->size(), 1u);
  EXPECT_EQ(seq_->time(0), 0.0);
  EXPECT_EQ(vol().dimensions(), glm::ivec3(kSize));
  EXPECT_EQ(vol().voxelType(), VoxelType::UInt8);
  EXPECT_EQ(vol().valueRange(), glm::dvec2(0.0, 220.0));
  std::size_t bright = 0;
  for (std::byte b : vol().bytes()) bright += static_cast<int>(b) > 110;
  const double fraction = static_cast<double>(bright) / vol().voxelCount();
  EXPECT_GT(fraction, 0.002);
  EXPECT_LT(fraction, 0.05) << "an angiogram is mostly dark";
  EXPECT_EQ(vol().valueAt(0, 0, 0), 0.0);
  EXPECT_EQ(vol().valueAt(kSize - 1, kSize - 1, kSize - 1), 0.0);
}

TEST_F(Vessels, CentreLinesAreBright) {
  ASSERT_EQ(g.segments.size(), 11u);
  for (std::size_t s = 0; s < g.segments.size(); ++s) {
    const auto& seg = g.segments[s];
    EXPECT_GE(seg.radius * kSize, 1.5f) << seg.name << " is thinner than the grid can show";
    for (int k = 0; k <= 10; ++k) {
      const glm::vec3 p = seg.start + (seg.end - seg.start) * (k / 10.0f);
      EXPECT_EQ(sample(vol(), p), 220.0) << seg.name << " at " << k / 10.0f;
      EXPECT_LT(g.signedDistance(p), 0.0f);
    }
    if (seg.parent >= 0) {
      // A branch starts on its parent's centre line.
      const auto& parent = g.segments[seg.parent];
      const glm::vec3 ab = parent.end - parent.start;
      const float t = std::clamp(glm::dot(seg.start - parent.start, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
      EXPECT_LT(glm::length(parent.start + t * ab - seg.start), 1e-5f) << seg.name;
    }
  }
  // Away from every tube it is dark.
  EXPECT_EQ(sample(vol(), {0.40f, 0.70f, 0.50f}), 0.0);
  EXPECT_EQ(sample(vol(), {0.60f, 0.70f, 0.50f}), 0.0);
  EXPECT_EQ(sample(vol(), {0.50f, 0.70f, 0.85f}), 0.0);
}

TEST_F(Vessels, CrossHairRowCrossesThreeVesselsAtDistinctDepths) {
  const auto probes = g.depthProbes();
  ASSERT_EQ(probes.size(), 3u);
  EXPECT_EQ(g.segments[probes[0].segment].name, "left");
  EXPECT_EQ(g.segments[probes[1].segment].name, "middle");
  EXPECT_EQ(g.segments[probes[2].segment].name, "right");
  EXPECT_NEAR(probes[0].frontXY.x, 0.30f, 1e-6f);
  EXPECT_NEAR(probes[1].frontXY.x, 0.50f, 1e-6f);
  EXPECT_NEAR(probes[2].frontXY.x, 0.70f, 1e-6f);
  EXPECT_NEAR(probes[0].z, 0.76f, 1e-6f);
  EXPECT_NEAR(probes[1].z, 0.50f, 1e-6f);
  EXPECT_NEAR(probes[2].z, 0.24f, 1e-6f);
  // In the volume: along each probe's front-view ray the first hit is the
  // near surface of that vessel (z + radius), so the three depths are ordered
  // left (nearest) > middle > right (farthest) and at least 0.2 apart.
  std::vector<float> hits;
  for (const auto& p : probes) {
    const float hit = firstHitZ(vol(), p.frontXY, 110.0);
    EXPECT_NEAR(hit, p.z + p.radius, 1.5f / kSize) << g.segments[p.segment].name;
    hits.push_back(hit);
  }
  EXPECT_GT(hits[0] - hits[1], 0.2f);
  EXPECT_GT(hits[1] - hits[2], 0.2f);
  // Between the three vessels the row is empty: three separate bands.
  for (float x : {0.20f, 0.40f, 0.60f, 0.80f}) {
    EXPECT_EQ(firstHitZ(vol(), {x, g.probeRowY}, 1.0), -1.0f) << "x " << x;
  }
}

TEST_F(Vessels, OverlapsInTheFrontViewHideTheFartherVessel) {
  const auto overlaps = g.frontViewOverlaps();
  ASSERT_GE(overlaps.size(), 4u);
  bool frontOverMiddle = false;
  for (const auto& o : overlaps) {
    EXPECT_GT(o.frontZ - o.backZ, 0.2f) << "overlapping vessels must be clearly apart in depth";
    // The first hit along the ray is the front vessel's near surface ...
    const float hit = firstHitZ(vol(), o.frontXY, 110.0);
    EXPECT_NEAR(hit, o.frontZ + g.segments[o.front].radius, 2.0f / kSize)
        << g.segments[o.front].name << " over " << g.segments[o.back].name;
    // ... and the farther vessel is there behind it.
    EXPECT_EQ(sample(vol(), {o.frontXY.x, o.frontXY.y, o.backZ}), 220.0) << g.segments[o.back].name;
    if (g.segments[o.front].name == "front crossing" && g.segments[o.back].name == "middle") {
      frontOverMiddle = true;
      EXPECT_NEAR(o.frontXY.x, 0.50f, 1e-5f);
      EXPECT_NEAR(o.frontXY.y, 0.587f, 1e-3f);
      EXPECT_NEAR(o.frontZ, 0.801f, 1e-3f);
      EXPECT_NEAR(o.backZ, 0.50f, 1e-5f);
    }
  }
  EXPECT_TRUE(frontOverMiddle);
}

TEST_F(Vessels, RadiiVaryAndEdgesAreSoft) {
  float thinnest = 1.0f, thickest = 0.0f;
  for (const auto& s : g.segments) {
    thinnest = std::min(thinnest, s.radius);
    thickest = std::max(thickest, s.radius);
  }
  EXPECT_GT(thickest, 3.0f * thinnest);
  // Across the middle vessel at y = 0.70 values ramp over about one voxel.
  const int j = static_cast<int>(0.70f * kSize), k = static_cast<int>(0.50f * kSize);
  int partial = 0;
  for (int i = static_cast<int>(0.40f * kSize); i < static_cast<int>(0.60f * kSize); ++i) {
    const double v = vol().valueAt(i, j, k);
    partial += v > 0.0 && v < 220.0;
  }
  EXPECT_GE(partial, 2);
  EXPECT_LE(partial, 4);
}

TEST_F(Vessels, SameBytesTwice) {
  const VolumeSequence a = makeVessels(kSize);
  ASSERT_TRUE(std::equal(a.step(0)->bytes().begin(), a.step(0)->bytes().end(), vol().bytes().begin()));
}

}  // namespace
}  // namespace voxflow
