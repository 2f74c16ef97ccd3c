// EdgeDetect on synthetic images with known edges: where the edges are,
// how thick, which channel and kernel, and what the threshold keeps.
#include <gtest/gtest.h>

#include <cmath>

#include "perception/edge_detect/edge_detect.h"
#include "perception/tests/unit/test_motion_helpers.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"

using namespace voxflow;

namespace {

// A disc of radius r around c: opaque grey inside (anti-aliased rim),
// transparent outside; depth `d` inside.
Image disc(int size, glm::vec2 c, float r, glm::vec4 straight = {0.8f, 0.8f, 0.8f, 1.0f}, float d = 0.3f) {
  Image img(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float dist = glm::length(glm::vec2(x + 0.5f, y + 0.5f) - c);
      const float a = std::clamp(r + 0.5f - dist, 0.0f, 1.0f);
      img.color(x, y) = glm::vec4(glm::vec3(straight) * straight.a * a, straight.a * a);
      if (a > 0.0f) img.depth(x, y) = d;
    }
  return img;
}

float distanceToCircle(int x, int y, glm::vec2 c, float r) {
  return glm::length(glm::vec2(x + 0.5f, y + 0.5f) - c) - r;
}

struct Measure {
  int pixels = 0;
  float area = 0.0f;  // sum of alpha
  float maxDistance = 0.0f;
};

Measure measure(const Image& edges, glm::vec2 c, float r) {
  Measure m;
  for (int y = 0; y < edges.height(); ++y)
    for (int x = 0; x < edges.width(); ++x) {
      const float a = edges.color(x, y).a;
      if (a <= 0.0f) continue;
      ++m.pixels;
      m.area += a;
      m.maxDistance = std::max(m.maxDistance, std::abs(distanceToCircle(x, y, c, r)));
    }
  return m;
}

}  // namespace

TEST(EdgeDetect, SobelOnAlphaFindsTheDiscRimAndOnlyIt) {
  const glm::vec2 c(64.3f, 60.7f);
  const float r = 30.0f;
  EdgeSettings s;
  s.channel = EdgeSettings::Channel::Alpha;
  s.threshold = 0.1f;
  s.color = {0.2f, 0.6f, 1.0f, 1.0f};
  const Image edges = detectEdges(disc(128, c, r), s);
  const Measure m = measure(edges, c, r);
  EXPECT_LE(m.maxDistance, 1.5f);
  // Thinned to about one pixel: the area is about the circumference.
  const float circumference = 2.0f * 3.14159265f * r;
  EXPECT_NEAR(m.area, circumference, 0.2f * circumference);
  // Full-coverage pixels carry exactly the edge colour, premultiplied.
  for (const auto& px : edges.colors()) {
    if (px.a == 1.0f) {
      EXPECT_EQ(px, glm::vec4(0.2f, 0.6f, 1.0f, 1.0f));
    }
  }
  // Transparent elsewhere: composes over other images.
  EXPECT_EQ(edges.color(64, 60), glm::vec4(0.0f));
  EXPECT_EQ(edges.color(2, 2), glm::vec4(0.0f));
}

TEST(EdgeDetect, AStepEdgeIsMarkedOnItsBrighterSide) {
  Image img(20, 10);
  for (int y = 0; y < 10; ++y)
    for (int x = 10; x < 20; ++x) img.color(x, y) = glm::vec4(1.0f);
  EdgeSettings s;
  s.thickness = 1.0f;
  const Image edges = detectEdges(img, s);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) EXPECT_EQ(edges.color(x, y).a, x == 10 ? 1.0f : 0.0f) << x << "," << y;
  // Normalised kernels: a unit step reads 0.5 on both of its pixels, for every kernel.
  for (auto k : {EdgeSettings::Kernel::Sobel, EdgeSettings::Kernel::Scharr, EdgeSettings::Kernel::Prewitt}) {
    s.kernel = k;
    const auto mag = gradientMagnitude(img, s);
    EXPECT_FLOAT_EQ(mag[5 * 20 + 9], 0.5f);
    EXPECT_FLOAT_EQ(mag[5 * 20 + 10], 0.5f);
    EXPECT_FLOAT_EQ(mag[5 * 20 + 12], 0.0f);
  }
}

TEST(EdgeDetect, ThicknessSetsTheWidthOfTheDrawnEdge) {
  const glm::vec2 c(64.0f, 64.0f);
  const float r = 35.0f;
  const float circumference = 2.0f * 3.14159265f * r;
  EdgeSettings s;
  float previous = 0.0f;
  for (float t : {1.0f, 3.0f, 5.0f, 8.0f}) {
    s.thickness = t;
    const Measure m = measure(detectEdges(disc(128, c, r), s), c, r);
    const float width = m.area / circumference;  // mean width in pixels
    EXPECT_NEAR(width, t, 0.25f * t + 0.3f) << "thickness " << t;
    EXPECT_GT(width, previous);
    EXPECT_LE(m.maxDistance, t / 2.0f + 1.5f);
    previous = width;
  }
}

TEST(EdgeDetect, ThresholdKeepsOnlyStrongEdges) {
  // Two discs: one opaque, one faint (alpha 0.15): a threshold between their
  // gradient lengths shows the strong one only.
  Image img = disc(128, {35, 64}, 20);
  const Image faint = disc(128, {95, 64}, 20, {1, 1, 1, 0.15f});
  for (std::size_t i = 0; i < img.colors().size(); ++i) img.colors()[i] += faint.colors()[i];
  EdgeSettings s;
  s.threshold = 0.03f;
  Image both = detectEdges(img, s);
  s.threshold = 0.2f;
  Image strong = detectEdges(img, s);
  auto countIn = [](const Image& e, int x0, int x1) {
    int n = 0;
    for (int y = 0; y < e.height(); ++y)
      for (int x = x0; x < x1; ++x) n += e.color(x, y).a > 0.0f;
    return n;
  };
  EXPECT_GT(countIn(both, 0, 64), 80);
  EXPECT_GT(countIn(both, 64, 128), 80);
  EXPECT_GT(countIn(strong, 0, 64), 80);
  EXPECT_EQ(countIn(strong, 64, 128), 0);
}

TEST(EdgeDetect, LuminanceAndDepthChannels) {
  // Same alpha everywhere, two grey levels: only luminance sees the edge.
  Image img(40, 20, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f), 0.5f);
  for (int y = 0; y < 20; ++y)
    for (int x = 20; x < 40; ++x) img.color(x, y) = glm::vec4(0.9f, 0.9f, 0.9f, 1.0f);
  for (int y = 10; y < 20; ++y)
    for (int x = 0; x < 40; ++x) img.depth(x, y) = 0.1f;  // a depth step between rows 9 and 10
  EdgeSettings s;
  s.channel = EdgeSettings::Channel::Alpha;
  EXPECT_EQ(measure(detectEdges(img, s), {0, 0}, 0).pixels, 0);
  s.channel = EdgeSettings::Channel::Luminance;
  const Image lum = detectEdges(img, s);
  for (int y = 0; y < 20; ++y) EXPECT_EQ(lum.color(20, y).a, 1.0f) << y;
  EXPECT_EQ(measure(lum, {0, 0}, 0).pixels, 20);
  s.channel = EdgeSettings::Channel::Depth;
  const Image depth = detectEdges(img, s);
  // On the nearer side of the depth step, and carrying the nearer depth.
  for (int x = 0; x < 40; ++x) {
    EXPECT_EQ(depth.color(x, 10).a, 1.0f) << x;
    EXPECT_EQ(depth.depth(x, 10), 0.1f);
    EXPECT_EQ(depth.color(x, 9).a, 0.0f);
  }
}

TEST(EdgeDetect, ScharrAndPrewittAlsoFindTheRim) {
  const glm::vec2 c(50.5f, 50.5f);
  for (auto k : {EdgeSettings::Kernel::Scharr, EdgeSettings::Kernel::Prewitt}) {
    EdgeSettings s;
    s.kernel = k;
    const Measure m = measure(detectEdges(disc(100, c, 25), s), c, 25);
    EXPECT_LE(m.maxDistance, 1.5f);
    EXPECT_GT(m.pixels, 120);
  }
}

TEST(EdgeDetect, ProcessorReadsItsProperties) {
  Network net;
  auto& src = motion_test::add<motion_test::ImageSource>(net, "src");
  src.fixed = std::make_shared<Image>(disc(64, {32, 32}, 15));
  auto& edge = net.add(std::make_unique<EdgeDetect>(), "edges");
  auto& sink = motion_test::add<Canvas>(net, "sink");
  sink.setSize({64, 64});
  net.connect("src.image", "edges.image");
  net.connect("edges.image", "sink.image");
  ASSERT_FALSE(edge.property("color")->fromJson("#ff8000"));
  ASSERT_FALSE(edge.property("thickness")->fromJson(3));
  Evaluator ev(net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  ASSERT_TRUE(sink.image());
  int full = 0;
  for (const auto& px : sink.image()->colors())
    if (px.a == 1.0f) {
      ++full;
      EXPECT_NEAR(px.g, 128.0f / 255.0f, 1e-5f);
    }
  EXPECT_GT(full, 2 * 3 * 15);  // ~3 px wide around a radius-15 circle
  EXPECT_TRUE(edge.property("kernel")->fromJson("laplace").has_value());  // not an option
}

TEST(EdgeDetect, TheRegionKeepsOnlyTheEdgesInsideIt) {
  const glm::vec2 c(64.0f, 64.0f);
  const float r = 40.0f;
  EdgeSettings s;
  s.thickness = 3.0f;
  const Image all = detectEdges(disc(128, c, r), s);
  s.region = {0.0f, 0.0f, 0.5f, 1.0f};  // the left half
  const Image left = detectEdges(disc(128, c, r), s);
  int inside = 0, outside = 0, allLeft = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      if (all.color(x, y).a > 0.0f && x < 64) ++allLeft;
      if (left.color(x, y).a <= 0.0f) continue;
      ++(x < 64 ? inside : outside);
      EXPECT_EQ(left.color(x, y), all.color(x, y)) << x << "," << y;  // inside, unchanged
    }
  EXPECT_EQ(outside, 0);  // not even the dilation crosses the border
  EXPECT_EQ(inside, allLeft);
  EXPECT_GT(inside, 200);
}

TEST(EdgeDetect, FragmentsAreMeasuredBeforeTheRegionCutsThem) {
  // The rim of a radius-30 disc is one fragment of ~190 pixels; a region
  // holding a sixth of it keeps that part although it alone is shorter
  // than the shortest fragment kept.
  EdgeSettings s;
  s.minLength = 100;
  s.region = {0.0f, 0.0f, 1.0f, 0.3f};
  const Image top = detectEdges(disc(128, {64, 64}, 30), s);
  int kept = 0;
  for (const auto& px : top.colors()) kept += px.a > 0.0f;
  EXPECT_GT(kept, 10);
  EXPECT_LT(kept, 100);
}

TEST(EdgeDetect, AnEmptyRegionIsRefusedNamingIt) {
  EdgeSettings s;
  s.region = {0.6f, 0.0f, 0.4f, 1.0f};
  try {
    detectEdges(disc(32, {16, 16}, 8), s);
    FAIL() << "an empty region was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("edge region"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x0 must be less than x1"), std::string::npos) << e.what();
  }
  // Pixel centres decide: the region (0.25, 0.25, 0.75, 0.75) of 8 x 8 is pixels 2..5.
  EXPECT_EQ(regionPixels({0.25f, 0.25f, 0.75f, 0.75f}, 8, 8), glm::ivec4(2, 2, 6, 6));
  EXPECT_EQ(regionPixels({0.0f, 0.0f, 1.0f, 1.0f}, 8, 4), glm::ivec4(0, 0, 8, 4));
}
