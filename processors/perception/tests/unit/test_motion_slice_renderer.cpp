// SliceRenderer on the heart phantom, whose geometry is known: tissue
// values along the left ventricle's +x axis, orientation of each axis,
// aspect fitting, depth.
#include <gtest/gtest.h>

#include "volume/slice_renderer/slice_renderer.h"
#include "phantoms/golf_ball.h"
#include "phantoms/heart.h"

using namespace voxflow;

namespace {

SliceSettings greyscale(SliceSettings::Axis axis, float position) {
  SliceSettings s;
  s.axis = axis;
  s.position = position;
  s.linear = false;
  s.transferFunction = TransferFunction({{0.0f, {0, 0, 0, 0}}, {1.0f, {1, 1, 1, 1}}});
  return s;
}

}  // namespace

TEST(SliceRenderer, AxialSliceThroughTheHeartShowsItsKnownTissues) {
  HeartGeometry g;
  const auto seq = makeHeart(64, g);
  const Volume& v = *seq.step(0);
  const float lvz = g.lvOuter.centre.z;
  auto s = greyscale(SliceSettings::Axis::Axial, lvz);
  const Image img = renderSlice(v, s, {64, 64});
  EXPECT_EQ(img.size(), glm::ivec2(64, 64));
  const float range = static_cast<float>(v.valueRange().y);
  // Pixel of a model point (x right, y up).
  auto at = [&](float mx, float my) { return img.color(int(mx * 64), int((1.0f - my) * 64)); };
  const glm::vec3 c = g.lvOuter.centre;
  const auto inner = g.leftVentricleInner(0), outer = g.leftVentricleOuter(0);
  const float blood = g.intensity(HeartTissue::Blood) / range, muscle = g.intensity(HeartTissue::Myocardium) / range;
  EXPECT_NEAR(at(c.x + 0.3f * inner.radii.x, c.y).a, blood, 0.02f);  // alpha = value with this TF
  EXPECT_NEAR(at(c.x + 0.5f * (inner.radii.x + outer.radii.x), c.y).a, muscle, 0.02f);
  EXPECT_EQ(at(0.01f, 0.5f), glm::vec4(0.0f));  // outside the body: air
  // Premultiplied grey of this linear TF: (v*v, v*v, v*v, v).
  const glm::vec4 m = at(c.x + 0.5f * (inner.radii.x + outer.radii.x), c.y);
  EXPECT_NEAR(m.r, m.a * m.a, 1e-5f);
}

TEST(SliceRenderer, OrientationOfEachAxis) {
  // The golf ball at step 0 sits left (x 0.22) and low (y 0.38), z 0.5.
  const auto seq = makeGolfBall(32);
  const Volume& v = *seq.step(0);
  auto covered = [](const Image& img, int x, int y) { return img.color(x, y).a > 0.5f; };
  // axial: x right, y up
  Image a = renderSlice(v, greyscale(SliceSettings::Axis::Axial, 0.5f), {32, 32});
  EXPECT_TRUE(covered(a, int(0.22f * 32), int((1 - 0.38f) * 32)));
  EXPECT_FALSE(covered(a, int(0.78f * 32), int((1 - 0.38f) * 32)));
  EXPECT_FALSE(covered(a, int(0.22f * 32), int(0.38f * 32)));
  // coronal (constant y = 0.38): x right, z up
  Image c = renderSlice(v, greyscale(SliceSettings::Axis::Coronal, 0.38f), {32, 32});
  EXPECT_TRUE(covered(c, int(0.22f * 32), 16));
  EXPECT_FALSE(covered(c, int(0.78f * 32), 16));
  // sagittal (constant x = 0.22): y right, z up
  Image s = renderSlice(v, greyscale(SliceSettings::Axis::Sagittal, 0.22f), {32, 32});
  EXPECT_TRUE(covered(s, int(0.38f * 32), 16));
  EXPECT_FALSE(covered(s, int(0.78f * 32), 16));
}

TEST(SliceRenderer, SliceIndexDepthAndAspect) {
  const auto seq = makeGolfBall(32);
  const Volume& v = *seq.step(3);
  auto s = greyscale(SliceSettings::Axis::Axial, 0.5f);
  EXPECT_EQ(sliceIndex(v, s), 16);
  s.slice = 40;
  EXPECT_EQ(sliceIndex(v, s), 31);  // clamped
  s.slice = 16;
  // A wide image: the square slice is fitted and centred.
  const Image img = renderSlice(v, s, {64, 32});
  EXPECT_EQ(img.color(5, 16), glm::vec4(0.0f));
  EXPECT_EQ(img.depth(5, 16), 1.0f);
  EXPECT_GT(img.color(32, 16).a, 0.5f);  // the ball's centre at step 3 is (0.5, 0.5)
  EXPECT_NEAR(img.depth(32, 16), 16.5f / 32.0f, 1e-6f);
  EXPECT_EQ(img.depthRange(), glm::vec2(0.0f, 150.0f));
  // Own size when nobody asks.
  EXPECT_EQ(renderSlice(v, s, {0, 0}).size(), glm::ivec2(32, 32));
}
