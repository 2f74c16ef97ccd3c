// The shared 2D drawing on CPU images (framework/voxflow/draw): exact
// coverage of rectangles and lines, over-blending of premultiplied colour,
// clipping, and real-font text (DejaVu Sans through stb_truetype).
#include <gtest/gtest.h>

#include "perception/draw/draw.h"
#include "perception/draw/text.h"

using namespace voxflow;

namespace {

int countCovered(const Image& img, float minAlpha = 0.01f) {
  int n = 0;
  for (const auto& c : img.colors()) n += c.a > minAlpha;
  return n;
}

glm::ivec4 boundingBox(const Image& img) {  // x0, y0, x1, y1 (inclusive); -1 when empty
  glm::ivec4 box(img.width(), img.height(), -1, -1);
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (img.color(x, y).a > 0.01f) box = {std::min(box.x, x), std::min(box.y, y), std::max(box.z, x), std::max(box.w, y)};
  return box;
}

}  // namespace

TEST(Draw, FillRectCoversExactlyItsPixelsAndBlendsOver) {
  Image img(10, 8, glm::vec4(0, 0, 1, 1), 0.5f);
  fillRect(img, {2, 3}, {4, 2}, glm::vec4(0.5f, 0, 0, 0.5f));  // half-transparent red, premultiplied
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 10; ++x) {
      const bool inside = x >= 2 && x < 6 && y >= 3 && y < 5;
      const glm::vec4 expected = inside ? glm::vec4(0.5f, 0, 0.5f, 1) : glm::vec4(0, 0, 1, 1);
      EXPECT_EQ(img.color(x, y), expected) << x << "," << y;
      EXPECT_EQ(img.depth(x, y), 0.5f);  // depth untouched
    }
}

TEST(Draw, FillRectClipsToTheImage) {
  Image img(4, 4);
  fillRect(img, {-2, -2}, {4, 10}, glm::vec4(1));
  EXPECT_EQ(countCovered(img), 2 * 4);
  fillRect(img, {10, 10}, {5, 5}, glm::vec4(1));  // fully outside: nothing, no crash
  fillRect(img, {1, 1}, {-3, 2}, glm::vec4(1));   // negative size: nothing
  EXPECT_EQ(countCovered(img), 8);
}

TEST(Draw, HorizontalLineOfThicknessOneCoversOneRow) {
  Image img(20, 10);
  drawLine(img, {2.0f, 5.5f}, {12.0f, 5.5f}, glm::vec4(1), 1.0f);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) {
      const float expected = (y == 5 && x >= 2 && x < 12) ? 1.0f : 0.0f;
      EXPECT_NEAR(img.color(x, y).a, expected, 1e-5f) << x << "," << y;
    }
}

TEST(Draw, ThickLineCoversItsWidth) {
  Image img(20, 20);
  drawLine(img, {10.5f, 2.0f}, {10.5f, 18.0f}, glm::vec4(0, 1, 0, 1), 3.0f);
  const auto box = boundingBox(img);
  EXPECT_EQ(box, glm::ivec4(9, 2, 11, 17));
  EXPECT_EQ(countCovered(img), 3 * 16);
  EXPECT_EQ(img.color(10, 10), glm::vec4(0, 1, 0, 1));
}

TEST(Draw, DiagonalLineIsAntiAliasedAndCoversItsArea) {
  Image img(40, 40);
  drawLine(img, {5, 5}, {35, 35}, glm::vec4(1), 2.0f);
  float area = 0;
  for (const auto& c : img.colors()) area += c.a;
  const float expected = std::sqrt(2.0f) * 30.0f * 2.0f;
  EXPECT_NEAR(area, expected, 0.1f * expected);
  // Pixels on the line are fully covered; some at its sides partially.
  EXPECT_NEAR(img.color(20, 20).a, 1.0f, 1e-5f);
  int partial = 0;
  for (const auto& c : img.colors()) partial += c.a > 0.05f && c.a < 0.95f;
  EXPECT_GT(partial, 10);
}

TEST(Draw, StrokeRectDrawsTheOutlineOnly) {
  Image img(12, 12);
  strokeRect(img, {1, 1}, {10, 8}, glm::vec4(1), 2);
  EXPECT_EQ(img.color(1, 1).a, 1.0f);
  EXPECT_EQ(img.color(2, 2).a, 1.0f);
  EXPECT_EQ(img.color(5, 5).a, 0.0f);
  EXPECT_EQ(img.color(10, 8).a, 1.0f);
  EXPECT_EQ(img.color(11, 9).a, 0.0f);
  EXPECT_EQ(countCovered(img), 10 * 8 - 6 * 4);
}

TEST(Text, UsesDejaVuSansWhenInstalled) {
  // fonts-dejavu-core is in scripts/install-deps.sh; without it text still
  // works with the bitmap fallback, but then this says so.
  if (!draw::hasTrueTypeFont()) GTEST_SKIP() << "no DejaVuSans.ttf: " << draw::fontName();
  EXPECT_NE(draw::fontName().find("DejaVu"), std::string::npos);
}

TEST(Text, SizeGrowsWithTextAndScale) {
  const auto one = textSize("t+1");
  const auto longer = textSize("t+1 and more");
  const auto twice = textSize("t+1", 2);
  EXPECT_EQ(one.y, draw::kTextPixelHeight);
  EXPECT_GT(one.x, 10);
  EXPECT_GT(longer.x, one.x);
  EXPECT_EQ(twice.y, 2 * draw::kTextPixelHeight);
  EXPECT_NEAR(twice.x, 2 * one.x, 3);
  EXPECT_EQ(textSize("a\nb").y, 2 * draw::kTextPixelHeight);
  EXPECT_EQ(textSize("").x, 0);
}

TEST(Text, DrawsInsideItsBoxWithTheGivenColour) {
  Image img(240, 60);
  const std::string text = "t\xE2\x88\x92" "3 \xE2\x80\xA6 t+3";  // "t−3 … t+3"
  const glm::ivec2 at(10, 12);
  drawText(img, at, text, glm::vec4(1, 0.5f, 0, 1), 2);
  const auto size = textSize(text, 2);
  const auto box = boundingBox(img);
  ASSERT_GE(box.z, 0) << "nothing drawn";
  EXPECT_GE(box.x, at.x - 1);
  EXPECT_GE(box.y, at.y - 1);
  EXPECT_LE(box.z, at.x + size.x + 1);
  EXPECT_LE(box.w, at.y + size.y + 1);
  EXPECT_GT(box.z - box.x, size.x / 2);  // it spans most of its width
  int full = 0;
  for (const auto& c : img.colors()) {
    if (c.a > 0.999f) {
      ++full;
      EXPECT_NEAR(c.r, 1.0f, 1e-5f);
      EXPECT_NEAR(c.g, 0.5f, 1e-5f);
      EXPECT_NEAR(c.b, 0.0f, 1e-5f);
    }
  }
  EXPECT_GT(full, 20);
}

TEST(Text, MinusAndEllipsisAreRealGlyphs) {
  if (!draw::hasTrueTypeFont()) GTEST_SKIP() << "bitmap fallback draws '-' and '...'";
  // A missing glyph would fall back to '?', which is as wide as in "?".
  const std::string minus = "\xE2\x88\x92", ellipsis = "\xE2\x80\xA6";
  Image a(40, 20), b(40, 20);
  drawText(a, {2, 2}, minus, glm::vec4(1));
  drawText(b, {2, 2}, "?", glm::vec4(1));
  EXPECT_NE(a.colors(), b.colors());
  // The minus is a horizontal bar: its ink is at most 2 rows tall.
  const auto box = boundingBox(a);
  EXPECT_LE(box.w - box.y, 2);
  EXPECT_GT(box.z - box.x, 4);
  EXPECT_GT(textSize(ellipsis).x, textSize(".").x);
}

TEST(Text, ClipsAtTheImageEdge) {
  Image img(20, 8);
  drawText(img, {12, -5}, "clipped text", glm::vec4(1), 2);  // mostly outside
  drawText(img, {-100, -100}, "gone", glm::vec4(1));
  SUCCEED();
}

TEST(Text, MalformedUtf8DoesNotCrash) {
  Image img(60, 20);
  drawText(img, {1, 1}, std::string("a\xFF\xE2\x88"), glm::vec4(1));
  EXPECT_GT(textSize(std::string("a\xFF")).x, 0);
}
