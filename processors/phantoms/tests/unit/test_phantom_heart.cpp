// The beating heart phantom: tissues where the geometry puts them, a left
// ventricle whose radii follow the known contraction, and context organs that
// stay put.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "phantoms/heart.h"

namespace voxflow {
namespace {

double sample(const Volume& v, glm::vec3 p) {
  const glm::ivec3 d = v.dimensions();
  const glm::ivec3 i = glm::clamp(glm::ivec3(glm::floor(p * glm::vec3(d))), glm::ivec3(0), d - 1);
  return v.valueAt(i.x, i.y, i.z);
}

class Heart : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { seq_ = new VolumeSequence(makeHeart(128)); }
  static void TearDownTestSuite() { delete seq_; }
  static const VolumeSequence& seq() { return *seq_; }
  static inline VolumeSequence* seq_ = nullptr;
  HeartGeometry g;
};

TEST_F(Heart, EightStepsOverOneCycle) {
  ASSERT_EQ(seq().size(), 8u);
  for (std::size_t t = 0; t < 8; ++t) {
    EXPECT_EQ(seq().step(t)->dimensions(), glm::ivec3(128));
    EXPECT_EQ(seq().step(t)->voxelType(), VoxelType::UInt8);
    EXPECT_NEAR(seq().time(t), 0.1 * t, 1e-12);
  }
  EXPECT_EQ(g.contraction(0), 0.0f);
  EXPECT_NEAR(g.contraction(4), 1.0f, 1e-6f);
  EXPECT_NEAR(g.contraction(2), 0.5f, 1e-6f);
  EXPECT_NEAR(g.contraction(1), g.contraction(7), 1e-6f);
  EXPECT_LT(g.contraction(1), g.contraction(2));
}

TEST_F(Heart, TissueIntensitiesAreDistinct) {
  const std::set<int> distinct(g.intensities.begin(), g.intensities.end());
  EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kHeartTissueCount));
  EXPECT_EQ(g.intensity(HeartTissue::Background), 0);
  EXPECT_GT(g.intensity(HeartTissue::Myocardium), g.intensity(HeartTissue::Blood));
  EXPECT_EQ(seq().step(0)->valueRange(), glm::dvec2(0.0, g.intensity(HeartTissue::Bone)));
}

TEST_F(Heart, OrgansWhereTheGeometrySaysAtEveryStep) {
  for (int t = 0; t < g.steps; ++t) {
    const Volume& v = *seq().step(t);
    const auto expect = [&](glm::vec3 p, HeartTissue tissue) {
      EXPECT_EQ(g.tissueAt(p, t), tissue) << "geometry at " << p.x << "," << p.y << "," << p.z;
      EXPECT_EQ(sample(v, p), g.intensity(tissue)) << "voxel at " << p.x << "," << p.y << "," << p.z << " step " << t;
    };
    expect(g.lvOuter.centre, HeartTissue::Blood);
    expect(g.rvInner.centre - glm::vec3(0.04f, 0.0f, 0.0f), HeartTissue::Blood);
    expect(g.lungs[0].centre, HeartTissue::Lung);
    expect(g.lungs[1].centre + glm::vec3(0.06f, 0.0f, 0.0f), HeartTissue::Lung);
    expect(g.liver.centre, HeartTissue::Liver);
    expect(g.vertebrae()[2].centre, HeartTissue::Bone);
    expect(g.discs()[2].centre, HeartTissue::Disc);
    expect({0.5f, 0.95f, 0.80f}, HeartTissue::Body);
    expect({0.02f, 0.5f, 0.5f}, HeartTissue::Background);
    expect({0.5f, 0.5f, 0.02f}, HeartTissue::Background);
    // Mid-wall of the left ventricle along +x.
    const float mid = 0.5f * (g.leftVentricleInner(t).radii.x + g.leftVentricleOuter(t).radii.x);
    expect(g.lvOuter.centre + glm::vec3(mid, 0.0f, 0.0f), HeartTissue::Myocardium);
  }
}

// Walks the grid row through `centre` (a voxel centre) towards +x and
// returns where the values cross the midpoint between intensities `from`
// and `to`, as a model-space distance from `centre`; the partial-volume ramp
// is linear, so interpolating between two voxels gives sub-voxel precision.
float crossing(const Volume& v, glm::vec3 centre, double from, double to) {
  const int n = v.dimensions().x;
  const glm::ivec3 c(glm::floor(centre * float(n)));
  const double level = 0.5 * (from + to);
  for (int x = c.x; x + 1 < n; ++x) {
    const double a = v.valueAt(x, c.y, c.z), b = v.valueAt(x + 1, c.y, c.z);
    const bool rising = from < to;
    if (rising ? (a < level && b >= level) : (a > level && b <= level)) {
      const double f = (level - a) / (b - a);
      return static_cast<float>((x + f - c.x) / n);
    }
  }
  return -1.0f;
}

TEST_F(Heart, LeftVentricleRadiiFollowTheContraction) {
  const double blood = g.intensity(HeartTissue::Blood);
  const double muscle = g.intensity(HeartTissue::Myocardium);
  const double lung = g.intensity(HeartTissue::Lung);
  const float voxel = 1.0f / 128.0f;
  // Centre the probe on a voxel centre so the profile runs along a grid row.
  const glm::vec3 centre = (glm::floor(g.lvOuter.centre * 128.0f) + 0.5f) / 128.0f;
  std::vector<float> inner, outer;
  for (int t = 0; t < g.steps; ++t) {
    const Volume& v = *seq().step(t);
    const float measuredInner = crossing(v, centre, blood, muscle);
    const float measuredOuter = crossing(v, centre, muscle, lung);
    const float expectedInner = g.leftVentricleInner(t).radii.x + (g.lvOuter.centre.x - centre.x);
    const float expectedOuter = g.leftVentricleOuter(t).radii.x + (g.lvOuter.centre.x - centre.x);
    EXPECT_NEAR(measuredInner, expectedInner, 0.5f * voxel) << "step " << t;
    EXPECT_NEAR(measuredOuter, expectedOuter, 0.5f * voxel) << "step " << t;
    inner.push_back(measuredInner);
    outer.push_back(measuredOuter);
  }
  // End-systole (step 4) against end-diastole (step 0): the cavity shrinks
  // by 30 %, the outside by 12 %, so the wall thickens.
  EXPECT_NEAR(inner[0] - inner[4], 0.30f * g.lvInner.radii.x, voxel);
  EXPECT_NEAR(outer[0] - outer[4], 0.12f * g.lvOuter.radii.x, voxel);
  EXPECT_GT(outer[4] - inner[4], outer[0] - inner[0] + voxel);  // by ~1.3 voxels at 128
  // Relaxing again: symmetric about end-systole.
  EXPECT_NEAR(inner[3], inner[5], 0.25f * voxel);
  EXPECT_NEAR(outer[1], outer[7], 0.25f * voxel);
  EXPECT_GT(inner[2], inner[3]);
  EXPECT_LT(inner[5], inner[6]);
}

TEST_F(Heart, ContextDoesNotMoveButTheHeartDoes) {
  // Rows below the heart (y < 0.3) are identical in all steps.
  const int n = 128;
  const std::size_t belowHeart = static_cast<std::size_t>(0.3 * n) * n;  // voxels per z-slab row range
  for (int t = 1; t < g.steps; ++t) {
    const auto a = seq().step(0)->bytes(), b = seq().step(t)->bytes();
    for (int z = 0; z < n; ++z) {
      const std::size_t slab = static_cast<std::size_t>(z) * n * n;
      ASSERT_TRUE(std::equal(a.begin() + slab, a.begin() + slab + belowHeart, b.begin() + slab)) << "step " << t;
    }
  }
  const auto a = seq().step(0)->bytes(), b = seq().step(4)->bytes();
  EXPECT_FALSE(std::equal(a.begin(), a.end(), b.begin()));
}

TEST_F(Heart, SameBytesTwice) {
  const VolumeSequence a = makeHeart(40), b = makeHeart(40);
  for (std::size_t t = 0; t < a.size(); ++t) {
    ASSERT_TRUE(std::equal(a.step(t)->bytes().begin(), a.step(t)->bytes().end(), b.step(t)->bytes().begin()));
  }
  EXPECT_THROW(makeHeart(7), std::invalid_argument);
}

}  // namespace
}  // namespace voxflow
