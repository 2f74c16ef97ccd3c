// Phantoms by name: the names, makePhantom's grids and determinism.
#include <algorithm>

#include <gtest/gtest.h>

#include "phantoms/phantom.h"

namespace voxflow {
namespace {

TEST(Phantom, NamesRoundTrip) {
  for (Phantom p : {Phantom::GolfBall, Phantom::Heart, Phantom::Vessels}) {
    ASSERT_TRUE(phantomFromName(phantomName(p)).has_value());
    EXPECT_EQ(*phantomFromName(phantomName(p)), p);
    EXPECT_NE(phantomNames().find(phantomName(p)), std::string_view::npos);
  }
  EXPECT_EQ(phantomName(Phantom::GolfBall), "golfball");
  EXPECT_EQ(phantomName(Phantom::Heart), "heart");
  EXPECT_EQ(phantomName(Phantom::Vessels), "vessels");
  EXPECT_FALSE(phantomFromName("golf_ball").has_value());
  EXPECT_FALSE(phantomFromName("").has_value());
}

TEST(Phantom, MakePhantomGivesTheRequestedGrid) {
  struct Case {
    Phantom p;
    std::size_t steps;
  };
  for (const Case c : {Case{Phantom::GolfBall, 7}, Case{Phantom::Heart, 8}, Case{Phantom::Vessels, 1}}) {
    const VolumeSequence seq = makePhantom(c.p, 32);
    EXPECT_EQ(seq.size(), c.steps) << phantomName(c.p);
    const Volume& v = *seq.step(0);
    EXPECT_EQ(v.dimensions(), glm::ivec3(32)) << phantomName(c.p);
    EXPECT_EQ(v.voxelType(), VoxelType::UInt8);
    EXPECT_EQ(v.spacing().x, v.spacing().z) << "isotropic";
    EXPECT_GT(v.valueRange().y, 100.0);
    EXPECT_EQ(v.valueRange().x, 0.0);
    // Centred at the world origin like every volume.
    const glm::vec3 c0 = glm::vec3(v.modelToWorld() * glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    EXPECT_NEAR(glm::length(c0), 0.0f, 1e-4f);
  }
  EXPECT_EQ(makePhantom(Phantom::Heart).step(0)->dimensions(), glm::ivec3(128)) << "default size";
  EXPECT_THROW(makePhantom(Phantom::Vessels, 0), std::invalid_argument);
}

TEST(Phantom, DeterministicBytes) {
  for (Phantom p : {Phantom::GolfBall, Phantom::Heart, Phantom::Vessels}) {
    const VolumeSequence a = makePhantom(p, 64), b = makePhantom(p, 64);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t t = 0; t < a.size(); ++t) {
      const auto x = a.step(t)->bytes(), y = b.step(t)->bytes();
      EXPECT_TRUE(std::equal(x.begin(), x.end(), y.begin())) << phantomName(p) << " step " << t;
    }
    // Steps differ where the phantom moves.
    if (a.size() > 1) {
      const auto x = a.step(0)->bytes(), y = a.step(a.size() / 2)->bytes();
      EXPECT_FALSE(std::equal(x.begin(), x.end(), y.begin())) << phantomName(p);
    }
  }
}

}  // namespace
}  // namespace voxflow
