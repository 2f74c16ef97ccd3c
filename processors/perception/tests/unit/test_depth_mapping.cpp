// The depth colour coding of the cross-hair (paper section 4.1), as functions.
#include <gtest/gtest.h>

#include "perception/depth_mapping.h"

using namespace voxflow;
using namespace voxflow::depth;

namespace {
const TransferFunction kRedBlack = gradientFunction(Gradient::RedBlack, {});
const TransferFunction kRainbow = gradientFunction(Gradient::Rainbow, {});
}  // namespace

TEST(DepthMapping, ThePapersExampleGetsBrightRedDarkRedAndBlack) {
  // Depths 0.7, 0.9, 0.8 under the cross-hair, red -> black, near = bright red.
  RelativeMapping m({0.7f, 0.9f, 0.8f}, 0.01f);
  ASSERT_EQ(m.groups().size(), 3u);
  EXPECT_FLOAT_EQ(m.map(0.7f), 0.0f);
  EXPECT_FLOAT_EQ(m.map(0.8f), 0.5f);
  EXPECT_FLOAT_EQ(m.map(0.9f), 1.0f);
  EXPECT_EQ(gradientColor(kRedBlack, m.map(0.7f)), glm::vec4(1, 0, 0, 1));    // bright red
  EXPECT_EQ(gradientColor(kRedBlack, m.map(0.8f)), glm::vec4(0.5, 0, 0, 1));  // dark red
  EXPECT_EQ(gradientColor(kRedBlack, m.map(0.9f)), glm::vec4(0, 0, 0, 1));    // black
  // Absolute: three nearly equal shades of dark red instead.
  EXPECT_NEAR(gradientColor(kRedBlack, 0.7f).r, 0.3f, 1e-6f);
  EXPECT_NEAR(gradientColor(kRedBlack, 0.8f).r, 0.2f, 1e-6f);
  EXPECT_NEAR(gradientColor(kRedBlack, 0.9f).r, 0.1f, 1e-6f);
}

TEST(DepthMapping, DepthsWithinTheToleranceAreOneDistinctDepthAndBackgroundIsNone) {
  // A vessel's curved surface (0.400 .. 0.420 in steps of 0.002), another
  // vessel at 0.6, background.
  std::vector<float> d;
  for (int i = 0; i <= 10; ++i) d.push_back(0.4f + 0.002f * i);
  d.insert(d.end(), {0.6f, 0.601f, 1.0f, 1.0f});
  auto groups = groupDepths(d, 0.01f);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_FLOAT_EQ(groups[0].nearest, 0.4f);
  EXPECT_NEAR(groups[0].farthest, 0.42f, 1e-6f);
  EXPECT_EQ(groups[0].count, 11);
  EXPECT_EQ(groups[1].count, 2);
  EXPECT_EQ(groupDepths({1.0f, 1.0f}, 0.01f).size(), 0u);
  // A tolerance of zero: every different value is distinct.
  EXPECT_EQ(groupDepths({0.1f, 0.1f, 0.2f, 0.3f}, 0.0f).size(), 3u);
}

TEST(DepthMapping, EachDistinctDepthGetsItsOwnSubIntervalByRankAndKeepsItsOrderInside) {
  std::vector<float> d;
  for (int i = 0; i <= 10; ++i) d.push_back(0.30f + 0.003f * i);  // group 0: 0.30 .. 0.33
  for (int i = 0; i <= 10; ++i) d.push_back(0.50f + 0.003f * i);  // group 1
  for (int i = 0; i <= 10; ++i) d.push_back(0.55f + 0.003f * i);  // group 2: close behind group 1
  RelativeMapping m(d, 0.01f, /*spread=*/1.0f);
  ASSERT_EQ(m.groups().size(), 3u);
  for (int g = 0; g < 3; ++g) {
    EXPECT_NEAR(m.groups()[g].tStart, g / 3.0f, 1e-5f);
    EXPECT_NEAR(m.groups()[g].tEnd, (g + 1) / 3.0f, 1e-5f);
  }
  // Order inside an interval, and across intervals: monotonic in depth.
  std::sort(d.begin(), d.end());
  for (std::size_t i = 1; i < d.size(); ++i) EXPECT_LE(m.map(d[i - 1]), m.map(d[i])) << d[i];
  // Groups 1 and 2 lie 0.05 apart (absolute colours differ by 5%) and get
  // intervals a third of the gradient apart.
  EXPECT_NEAR(m.map(0.55f) - m.map(0.50f), 1.0f / 3.0f, 1e-5f);
  // Nearest = start of the gradient, farthest = its end.
  EXPECT_FLOAT_EQ(m.map(0.30f), 0.0f);
  EXPECT_NEAR(m.map(0.58f), 1.0f, 1e-5f);
}

TEST(DepthMapping, TheSpreadIsThePartOfItsIntervalAGroupsOwnExtentUses) {
  std::vector<float> d;
  for (int g = 0; g < 3; ++g)
    for (int i = 0; i <= 4; ++i) d.push_back(0.2f + 0.3f * g + 0.005f * i);  // three vessels 0.02 deep
  // Half (the default): group i covers [i, i + 0.5] / 2.5, a gap to the next.
  RelativeMapping half(d, 0.01f);
  for (int g = 0; g < 3; ++g) {
    EXPECT_NEAR(half.groups()[g].tStart, g / 2.5f, 1e-5f);
    EXPECT_NEAR(half.groups()[g].tEnd, (g + 0.5f) / 2.5f, 1e-5f);
  }
  EXPECT_LT(half.map(0.205f), half.map(0.21f));  // order kept inside
  // Zero: one colour per distinct depth, spread over the whole gradient.
  RelativeMapping none(d, 0.01f, 0.0f);
  for (int g = 0; g < 3; ++g) {
    EXPECT_FLOAT_EQ(none.map(0.2f + 0.3f * g), g / 2.0f);
    EXPECT_FLOAT_EQ(none.map(0.21f + 0.3f * g), g / 2.0f);
  }
}

TEST(DepthMapping, ADepthOutsideEveryGroupTakesTheNearestGroupEdge) {
  RelativeMapping m({0.2f, 0.21f, 0.6f, 0.62f}, 0.05f);
  ASSERT_EQ(m.groups().size(), 2u);
  EXPECT_FLOAT_EQ(m.map(0.1f), 0.0f);
  EXPECT_FLOAT_EQ(m.map(0.25f), m.groups()[0].tEnd);
  EXPECT_FLOAT_EQ(m.map(0.55f), m.groups()[1].tStart);
  EXPECT_FLOAT_EQ(m.map(0.9f), 1.0f);
  EXPECT_FLOAT_EQ(RelativeMapping({}, 0.01f).map(0.3f), 0.3f);
  // One single depth: the start of the gradient.
  EXPECT_FLOAT_EQ(RelativeMapping({0.4f, 0.4f}, 0.01f).map(0.4f), 0.0f);
}

TEST(DepthMapping, TheRainbowOfSection52RunsRedGreenYellowBlueFromNearToFar) {
  EXPECT_EQ(gradientColor(kRainbow, 0.0f), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(gradientColor(kRainbow, 1.0f / 3.0f), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(gradientColor(kRainbow, 2.0f / 3.0f), glm::vec4(1, 1, 0, 1));
  EXPECT_EQ(gradientColor(kRainbow, 1.0f), glm::vec4(0, 0, 1, 1));
  // A custom ramp is used as given, opaque.
  TransferFunction custom({TransferKey{0.0f, {0, 1, 1, 0.2f}}, TransferKey{1.0f, {1, 0, 1, 0.2f}}});
  EXPECT_EQ(gradientColor(gradientFunction(Gradient::Custom, custom), 0.5f), glm::vec4(0.5f, 0.5f, 1, 1));
  EXPECT_EQ(gradientFromName("rainbow"), Gradient::Rainbow);
  EXPECT_FALSE(gradientFromName("viridis"));
}
