// The golf ball phantom: a bright dimpled ball on black that moves by the
// known offset each step, with dimples where the geometry says.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "phantoms/golf_ball.h"

namespace voxflow {
namespace {

// The voxel whose cell contains model point p (voxel centres at (i+0.5)/n).
double sample(const Volume& v, glm::vec3 p) {
  const glm::ivec3 d = v.dimensions();
  const glm::ivec3 i = glm::clamp(glm::ivec3(glm::floor(p * glm::vec3(d))), glm::ivec3(0), d - 1);
  return v.valueAt(i.x, i.y, i.z);
}

glm::dvec3 centroid(const Volume& v) {
  const glm::ivec3 d = v.dimensions();
  glm::dvec3 sum(0.0);
  double mass = 0.0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        const double w = v.valueAt(x, y, z);
        sum += w * (glm::dvec3(x, y, z) + 0.5) / glm::dvec3(d);
        mass += w;
      }
  return sum / mass;
}

class GolfBall : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { seq_ = new VolumeSequence(makeGolfBall(128)); }
  static void TearDownTestSuite() { delete seq_; }
  static const VolumeSequence& seq() { return *seq_; }
  static inline VolumeSequence* seq_ = nullptr;
  GolfBallGeometry g;
};

TEST_F(GolfBall, SevenUint8StepsOf128Cubed) {
  ASSERT_EQ(seq().size(), 7u);
  for (std::size_t t = 0; t < seq().size(); ++t) {
    EXPECT_EQ(seq().step(t)->dimensions(), glm::ivec3(128));
    EXPECT_EQ(seq().step(t)->voxelType(), VoxelType::UInt8);
    EXPECT_DOUBLE_EQ(seq().time(t), static_cast<double>(t));
    EXPECT_EQ(seq().step(t)->valueRange(), glm::dvec2(0.0, 200.0));
    EXPECT_NEAR(seq().step(t)->worldExtent().x, g.worldSize, 1e-3f);
  }
}

TEST_F(GolfBall, InsideBrightOutsideDarkAtEveryStep) {
  const float r = g.radius;
  for (int t = 0; t < g.steps; ++t) {
    const Volume& v = *seq().step(t);
    const glm::vec3 c = g.centre(t);
    EXPECT_EQ(sample(v, c), 200.0) << "step " << t;
    for (int axis = 0; axis < 3; ++axis) {
      for (float sign : {-1.0f, 1.0f}) {
        glm::vec3 dir(0.0f);
        dir[axis] = sign;
        // 0.8 r is below every dimple (they are 0.08 r deep).
        EXPECT_EQ(sample(v, c + 0.8f * r * dir), 200.0) << "step " << t << " axis " << axis;
        EXPECT_EQ(sample(v, c + 1.15f * r * dir), 0.0) << "step " << t << " axis " << axis;
      }
    }
    // Where the previous ball was (far enough away) it is dark now.
    if (t >= 3) {
      EXPECT_EQ(sample(v, g.centre(t - 3)), 0.0) << "step " << t;
    }
  }
}

TEST_F(GolfBall, MovesByTheKnownOffset) {
  const glm::vec3 offset = g.offsetPerStep();
  EXPECT_NEAR(offset.x, (0.78f - 0.22f) / 6.0f, 1e-6f);
  EXPECT_NEAR(offset.y, (0.62f - 0.38f) / 6.0f, 1e-6f);
  EXPECT_EQ(offset.z, 0.0f);
  const double voxel = 1.0 / 128.0;
  glm::dvec3 previous(0.0);
  for (int t = 0; t < g.steps; ++t) {
    const glm::dvec3 c = centroid(*seq().step(t));
    // The dimple pattern is not perfectly symmetric: allow a quarter voxel.
    EXPECT_NEAR(c.x, g.centre(t).x, 0.25 * voxel) << "step " << t;
    EXPECT_NEAR(c.y, g.centre(t).y, 0.25 * voxel) << "step " << t;
    EXPECT_NEAR(c.z, g.centre(t).z, 0.25 * voxel) << "step " << t;
    if (t > 0) {
      EXPECT_NEAR(c.x - previous.x, offset.x, 0.5 * voxel) << "step " << t;
      EXPECT_NEAR(c.y - previous.y, offset.y, 0.5 * voxel) << "step " << t;
    }
    previous = c;
  }
  EXPECT_NEAR(glm::length(g.centre(6) - g.end), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(g.centre(0) - g.start), 0.0f, 1e-6f);
}

TEST_F(GolfBall, VoxelsFollowTheSignedDistance) {
  // Every voxel more than a voxel inside the geometry is full, more than a
  // voxel outside is empty (checked on a 64^3 grid, all steps).
  const int n = 64;
  const VolumeSequence small = makeGolfBall(n);
  const float voxel = 1.0f / n;
  for (int t = 0; t < g.steps; ++t) {
    const Volume& v = *small.step(t);
    int wrong = 0;
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const float d = g.signedDistance((glm::vec3(x, y, z) + 0.5f) / float(n), t);
          const double value = v.valueAt(x, y, z);
          const bool bad = (d < -voxel && value != 200.0) || (d > voxel && value != 0.0) ||
                           (std::fabs(d) < 0.45f * voxel && (value <= 0.0 || value >= 200.0));  // soft edge
          if (bad && ++wrong < 5) ADD_FAILURE() << "voxel " << x << "," << y << "," << z << " d " << d / voxel << " voxels, value " << value;
        }
    EXPECT_EQ(wrong, 0) << "step " << t;
  }
}

TEST_F(GolfBall, HasDimplesThatTurnWithTheBall) {
  const auto dirs0 = g.dimpleDirections(0);
  EXPECT_GE(dirs0.size(), 90u);
  EXPECT_LE(dirs0.size(), 130u);
  // At 256^3 the pits are ~3 voxels deep: halfway down a pit is empty,
  // the same depth under the undimpled sphere is solid.
  const int n = 256;
  GolfBallGeometry one = g;
  one.steps = 2;
  const VolumeSequence big = makeGolfBall(n, one);
  const float depth = one.dimpleDepth * one.radius;
  int emptyInPits = 0, checked = 0;
  for (int t = 0; t < 2; ++t) {
    const auto dirs = one.dimpleDirections(t);
    for (const glm::vec3& d : dirs) {
      const glm::vec3 p = one.centre(t) + (one.radius - 0.5f * depth) * d;
      if (one.signedDistance(p, t) < 1.0f / n) continue;  // not clearly inside a pit
      ++checked;
      if (sample(*big.step(t), p) == 0.0) ++emptyInPits;
    }
  }
  EXPECT_GE(checked, 150);
  EXPECT_EQ(emptyInPits, checked);
  // Directions at step 1 are those of step 0 turned by spinPerStep about z.
  const auto dirs1 = g.dimpleDirections(1);
  ASSERT_EQ(dirs1.size(), dirs0.size());
  const float a = g.spinPerStep;
  for (std::size_t i = 0; i < dirs0.size(); ++i) {
    const glm::vec3 turned(dirs0[i].x * std::cos(a) - dirs0[i].y * std::sin(a),
                           dirs0[i].x * std::sin(a) + dirs0[i].y * std::cos(a), dirs0[i].z);
    EXPECT_NEAR(glm::length(turned - dirs1[i]), 0.0f, 1e-5f);
  }
  // A pit centre direction is outside the ball at the surface, the sphere
  // between pits is not.
  EXPECT_GT(g.signedDistance(g.centre(2) + g.radius * 0.99f * g.dimpleDirections(2)[10], 2), 0.0f);
}

TEST_F(GolfBall, SameBytesTwiceAndSizeIsAParameter) {
  const VolumeSequence a = makeGolfBall(48), b = makeGolfBall(48);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t t = 0; t < a.size(); ++t) {
    ASSERT_TRUE(std::equal(a.step(t)->bytes().begin(), a.step(t)->bytes().end(), b.step(t)->bytes().begin()));
  }
  EXPECT_EQ(a.step(0)->dimensions(), glm::ivec3(48));
  EXPECT_NEAR(a.step(0)->spacing().x, g.worldSize / 48.0f, 1e-5f);
  EXPECT_THROW(makeGolfBall(4), std::invalid_argument);
  GolfBallGeometry nine;
  nine.steps = 9;
  EXPECT_EQ(makeGolfBall(32, nine).size(), 9u);
}

}  // namespace
}  // namespace voxflow
