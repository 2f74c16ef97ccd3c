// Silhouette on images of known content: a covered disc on a transparent
// background is outlined exactly on its rim pixels (thickness 1), a
// thicker line widens inwards and outwards, a disc in front of a nearer/
// farther plane is outlined where the depth jumps, and a crease (a roof
// shape in depth) is found from the depth's second difference.
#include <gtest/gtest.h>

#include "perception/silhouette/silhouette.h"

namespace voxflow::test {
namespace {

// A w x w image: a disc of radius r at the centre (depth dDisc), the rest
// either transparent or a covered plane at depth dBack. Depth range 0..100 mm.
Image discImage(int w, float r, float dDisc, bool background, float dBack = 1.0f) {
  Image img(w, w);
  img.setDepthRange({0.0f, 100.0f});
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x) {
      const float dx = x + 0.5f - 0.5f * w, dy = y + 0.5f - 0.5f * w;
      if (dx * dx + dy * dy <= r * r) {
        img.color(x, y) = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
        img.depth(x, y) = dDisc;
      } else if (background) {
        img.color(x, y) = glm::vec4(0.2f, 0.2f, 0.2f, 1.0f);
        img.depth(x, y) = dBack;
      }
    }
  return img;
}

bool isRim(const Image& img, int x, int y) {
  if (img.color(x, y).a <= 0.5f) return false;
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k)
    if (img.color(x + dx[k], y + dy[k]).a <= 0.5f) return true;
  return false;
}

TEST(Silhouette, OutlinesTheCoverageExactlyOnTheRim) {
  const Image in = discImage(64, 20.0f, 0.3f, false);
  SilhouetteRule rule;
  rule.thickness = 1.0f;
  rule.color = {1.0f, 0.0f, 0.0f, 1.0f};
  const Image out = silhouette(in, rule);
  int rim = 0;
  for (int y = 1; y < 63; ++y)
    for (int x = 1; x < 63; ++x) {
      const bool expected = isRim(in, x, y);
      rim += expected;
      EXPECT_EQ(out.color(x, y), expected ? glm::vec4(1, 0, 0, 1) : glm::vec4(0.0f)) << x << "," << y;
      EXPECT_EQ(out.depth(x, y), expected ? 0.3f : 1.0f) << x << "," << y;
    }
  EXPECT_GT(rim, 100);  // about 2 pi 20
}

TEST(Silhouette, ThicknessWidensTheLine) {
  const Image in = discImage(64, 20.0f, 0.3f, false);
  SilhouetteRule rule;
  rule.thickness = 5.0f;
  const Image out = silhouette(in, rule);
  // Along the row through the centre the rim pixel is at x = 12 (centre 32, r 20);
  // a 5 px line covers 2 px each side of it fully.
  const int y = 32;
  for (int x = 10; x <= 14; ++x) EXPECT_NEAR(out.color(x, y).a, 1.0, 1e-6) << x;
  EXPECT_EQ(out.color(8, y).a, 0.0f);
  EXPECT_EQ(out.color(17, y).a, 0.0f);
  EXPECT_EQ(out.color(32, y).a, 0.0f) << "the disc's inside is not outlined";
}

TEST(Silhouette, DepthJumpsAreOutlinedOnTheNearSide) {
  // The disc at 30 mm over a covered plane at 80 mm: no coverage edge, a 50 mm jump.
  const Image in = discImage(64, 20.0f, 0.3f, true, 0.8f);
  SilhouetteRule rule;
  rule.thickness = 1.0f;
  rule.depthThreshold = 10.0f;
  const Image out = silhouette(in, rule);
  EXPECT_EQ(out.color(12, 32).a, 1.0f) << "the disc's rim (the near side)";
  EXPECT_EQ(out.color(11, 32).a, 0.0f) << "the plane beside it is not";
  EXPECT_EQ(out.color(32, 32).a, 0.0f);
  // With a threshold above the jump: nothing but... nothing (the plane covers everything).
  rule.depthThreshold = 60.0f;
  const Image none = silhouette(in, rule);
  for (const glm::vec4& c : none.colors()) ASSERT_EQ(c.a, 0.0f);
}

TEST(Silhouette, CreasesFromTheDepthsSecondDifference) {
  // A roof: depth 50 - |x - 32| mm, covered everywhere: one crease column at x = 32.
  Image in(64, 16);
  in.setDepthRange({0.0f, 100.0f});
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 64; ++x) {
      in.color(x, y) = glm::vec4(1.0f);
      in.depth(x, y) = (50.0f - std::abs(x - 32.0f)) / 100.0f;
    }
  SilhouetteRule rule;
  rule.thickness = 1.0f;
  rule.creaseThreshold = 1.0f;  // the kink's second difference is 2 mm; the slopes' 0
  const Image out = silhouette(in, rule);
  for (int y = 1; y < 15; ++y)
    for (int x = 1; x < 63; ++x) EXPECT_EQ(out.color(x, y).a, x == 32 ? 1.0f : 0.0f) << x << "," << y;
  rule.creaseThreshold = 0.0f;  // off
  const Image off = silhouette(in, rule);
  for (const glm::vec4& c : off.colors()) ASSERT_EQ(c.a, 0.0f);
}

}  // namespace
}  // namespace voxflow::test
