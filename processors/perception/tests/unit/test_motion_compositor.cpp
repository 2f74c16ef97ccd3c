// The per-pixel rules of Compositor (blend, mask by background colour,
// depth test) and DifferenceCompositor (current only / succeeding only /
// intersection), on tiny images whose every pixel is known.
#include <gtest/gtest.h>

#include "base/compositor/compositor.h"
#include "perception/difference_compositor/difference_compositor.h"

using namespace voxflow;
using image_rules::CoverageRule;

namespace {

glm::vec4 pm(glm::vec4 straight) { return premultiply(straight); }

// 4x1 images: [empty, a only, b only, both].
struct Pair {
  Image a{4, 1}, b{4, 1};
  glm::vec4 ca = pm({1.0f, 0.5f, 0.0f, 0.5f});
  glm::vec4 cb = pm({0.0f, 0.0f, 1.0f, 1.0f});
  Pair() {
    a.color(1, 0) = ca;
    a.depth(1, 0) = 0.4f;
    a.color(3, 0) = ca;
    a.depth(3, 0) = 0.6f;
    b.color(2, 0) = cb;
    b.depth(2, 0) = 0.5f;
    b.color(3, 0) = cb;
    b.depth(3, 0) = 0.2f;
  }
};

}  // namespace

TEST(Compositor, BlendIsAOverB) {
  Pair p;
  const Image out = compositeImages(p.a, p.b, CompositeMode::Blend);
  EXPECT_EQ(out.color(0, 0), glm::vec4(0.0f));
  EXPECT_EQ(out.color(1, 0), p.ca);
  EXPECT_EQ(out.color(2, 0), p.cb);
  EXPECT_EQ(out.color(3, 0), p.ca + p.cb * (1.0f - p.ca.a));
  EXPECT_EQ(out.depth(0, 0), 1.0f);
  EXPECT_EQ(out.depth(3, 0), 0.2f);  // the nearer
}

TEST(Compositor, MaskShowsBOnlyWhereAIsBackground) {
  Pair p;
  const Image out = compositeImages(p.a, p.b, CompositeMode::Mask);
  EXPECT_EQ(out.color(0, 0), glm::vec4(0.0f));
  EXPECT_EQ(out.color(1, 0), p.ca);  // a passes unchanged
  EXPECT_EQ(out.depth(1, 0), 0.4f);
  EXPECT_EQ(out.color(2, 0), p.cb);  // a is background there
  EXPECT_EQ(out.depth(2, 0), 0.5f);
  EXPECT_EQ(out.color(3, 0), p.ca);  // a covers: b hidden, even though b is nearer
  EXPECT_EQ(out.depth(3, 0), 0.6f);
}

TEST(Compositor, MaskByAnOpaqueBackgroundColourWithTolerance) {
  // a has an opaque dark-blue background (as after a Background processor),
  // with a little noise below the tolerance.
  const glm::vec4 bg(0.0f, 0.0f, 0.2f, 1.0f);
  Image a(3, 1, bg), b(3, 1, glm::vec4(1.0f));
  a.color(1, 0) = bg + glm::vec4(0.0f, 0.0f, 0.005f, 0.0f);
  a.color(2, 0) = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f);
  CoverageRule rule;
  rule.background = bg;
  rule.tolerance = 0.01f;
  const Image out = compositeImages(a, b, CompositeMode::Mask, rule);
  EXPECT_EQ(out.color(0, 0), glm::vec4(1.0f));
  EXPECT_EQ(out.color(1, 0), glm::vec4(1.0f));
  EXPECT_EQ(out.color(2, 0), a.color(2, 0));
  // With the alpha test every pixel of a is opaque, so a shows everywhere.
  rule.test = CoverageRule::Test::Alpha;
  const Image byAlpha = compositeImages(a, b, CompositeMode::Mask, rule);
  EXPECT_EQ(byAlpha.colors(), a.colors());
}

TEST(Compositor, DepthTestPutsTheNearerOnTop) {
  Pair p;
  const Image out = compositeImages(p.a, p.b, CompositeMode::DepthTest);
  EXPECT_EQ(out.color(1, 0), p.ca);
  EXPECT_EQ(out.color(2, 0), p.cb);
  EXPECT_EQ(out.color(3, 0), p.cb + p.ca * (1.0f - p.cb.a));  // b (0.2) is nearer than a (0.6)
  EXPECT_EQ(out.depth(3, 0), 0.2f);
}

TEST(Compositor, DepthRangesAreReconciled) {
  // The same world depth 150 mm in two images with different ranges.
  Image a(1, 1), b(1, 1);
  a.setDepthRange({100, 200});
  b.setDepthRange({50, 250});
  a.color(0, 0) = glm::vec4(1, 0, 0, 1);
  a.depth(0, 0) = 0.5f;   // 150 mm
  b.color(0, 0) = glm::vec4(0, 1, 0, 1);
  b.depth(0, 0) = 0.45f;  // 140 mm: nearer although 0.45 < 0.5 only by chance
  const Image out = compositeImages(a, b, CompositeMode::DepthTest);
  EXPECT_EQ(out.depthRange(), glm::vec2(50, 250));
  EXPECT_EQ(out.color(0, 0), glm::vec4(0, 1, 0, 1));
  EXPECT_NEAR(out.worldDepth(out.depth(0, 0)), 140.0f, 1e-3f);
  b.depth(0, 0) = 0.55f;  // 160 mm: now a is nearer
  EXPECT_EQ(compositeImages(a, b, CompositeMode::DepthTest).color(0, 0), glm::vec4(1, 0, 0, 1));
}

TEST(Compositor, DifferentSizesComposeIntoTheLarger) {
  Image a(2, 2, glm::vec4(1)), b(3, 1, glm::vec4(0, 0, 1, 1));
  const Image out = compositeImages(a, b, CompositeMode::Mask);
  EXPECT_EQ(out.size(), glm::ivec2(3, 2));
  EXPECT_EQ(out.color(2, 0), glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(out.color(2, 1), glm::vec4(0.0f));
}

TEST(DifferenceCompositor, FourDisjointSets) {
  Pair p;  // a = current, b = succeeding
  DifferenceSettings s;
  const Image out = differenceImage(p.a, p.b, s);
  // neither: the current image's background
  EXPECT_EQ(out.color(0, 0), glm::vec4(0.0f));
  // current only: brightness(current) * red, keeping current's alpha
  const float lumA = 0.2126f * p.ca.r + 0.7152f * p.ca.g + 0.0722f * p.ca.b;
  EXPECT_EQ(out.color(1, 0), glm::vec4(lumA, 0.0f, 0.0f, p.ca.a));
  EXPECT_EQ(out.depth(1, 0), 0.4f);
  // succeeding only: brightness(succeeding) * green
  const float lumB = 0.0722f;
  EXPECT_EQ(out.color(2, 0), glm::vec4(0.0f, lumB, 0.0f, 1.0f));
  EXPECT_EQ(out.depth(2, 0), 0.5f);
  // intersection: the current image as is
  EXPECT_EQ(out.color(3, 0), p.ca);
  EXPECT_EQ(out.depth(3, 0), 0.6f);
  s.intersectionShowsCurrent = false;
  const Image succ = differenceImage(p.a, p.b, s);
  EXPECT_EQ(succ.color(3, 0), p.cb);
  EXPECT_EQ(succ.depth(3, 0), 0.2f);
}

TEST(DifferenceCompositor, TintKeepsTheBrightnessAndTheTransferFunctionsAlpha) {
  // A half-transparent white pixel tinted red: straight colour (lum, 0, 0)
  // at alpha 0.5, i.e. premultiplied (0.5, 0, 0, 0.5).
  const glm::vec4 src = pm({1, 1, 1, 0.5f});
  const glm::vec4 t = tintByBrightness(src, {1, 0, 0, 1});
  EXPECT_NEAR(t.r, 0.5f, 1e-6f);
  EXPECT_EQ(t.g, 0.0f);
  EXPECT_EQ(t.a, 0.5f);
  // Straight brightness of the result equals that of the source.
  const glm::vec4 grey = pm({0.4f, 0.4f, 0.4f, 0.8f});
  const glm::vec4 g = tintByBrightness(grey, {0, 1, 0, 1});
  EXPECT_NEAR(g.g / g.a, 0.4f, 1e-6f);
  // Editable colours: any colour, its alpha multiplies.
  const glm::vec4 o = tintByBrightness(pm({1, 1, 1, 1}), {1, 0.5f, 0, 0.5f});
  EXPECT_NEAR(o.r, 0.5f, 1e-6f);
  EXPECT_NEAR(o.g, 0.25f, 1e-6f);
  EXPECT_NEAR(o.a, 0.5f, 1e-6f);
}

TEST(DifferenceCompositor, CoveredMeansDiffersFromTheBackgroundByMoreThanTheTolerance) {
  const glm::vec4 bg(0.1f, 0.1f, 0.1f, 1.0f);
  CoverageRule rule;
  rule.background = bg;
  rule.tolerance = 0.05f;
  EXPECT_EQ(classifyDifference(bg, bg, rule), DifferenceSet::Neither);
  EXPECT_EQ(classifyDifference(bg + glm::vec4(0.04f, 0, 0, 0), bg, rule), DifferenceSet::Neither);
  EXPECT_EQ(classifyDifference(bg + glm::vec4(0.06f, 0, 0, 0), bg, rule), DifferenceSet::CurrentOnly);
  EXPECT_EQ(classifyDifference(bg, glm::vec4(1), rule), DifferenceSet::SucceedingOnly);
  EXPECT_EQ(classifyDifference(glm::vec4(1), glm::vec4(1), rule), DifferenceSet::Both);
  rule.test = CoverageRule::Test::Alpha;
  rule.tolerance = 0.1f;
  EXPECT_EQ(classifyDifference(glm::vec4(0.05f), glm::vec4(0.2f), rule), DifferenceSet::SucceedingOnly);
}
