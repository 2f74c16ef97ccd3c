// DepthCrosshair on synthetic depth images: colours, untouched pixels,
// events and laziness. (The same on the ray-cast vessel phantom:
// tests/gl/test_depth_crosshair_vessels.cpp.)
#include <cstring>

#include <gtest/gtest.h>

#include "base/canvas/canvas.h"
#include "perception/depth_crosshair/depth_crosshair.h"
#include "perception/depth_mapping.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/event.h"
#include "voxflow/graph/network.h"

using namespace voxflow;

namespace {

// Emits a fixed image; has a camera whose trackball takes drags (like a renderer).
class ImageSource : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"TestImageSource", "Test Image Source", "Test", "Emits an image."};
  ImageSource() : Processor(processorInfo) {
    addPort(out);
    addProperty(camera);
  }
  ImageOutport out{"image"};
  CameraProperty camera{"camera", "Camera"};
  std::shared_ptr<const Image> image;
  int mouseEvents = 0;

 protected:
  void process(EvaluationContext&) override { out.setData(image); }
  void handleEvent(Event& e) override {
    if (dynamic_cast<MouseEvent*>(&e)) ++mouseEvents;
    Processor::handleEvent(e);
  }
};

constexpr int W = 64, H = 48;
// Three vertical "vessels" at normalised depths 0.7 (x 8..13), 0.9 (x 28..33)
// and 0.8 (x 48..53), each a little curved (nearest at its centre, +0.004 at
// its edges), on background (depth 1); grey colours that vary per pixel.
std::shared_ptr<Image> threeVessels() {
  auto img = std::make_shared<Image>(W, H, glm::vec4(0.0f), 1.0f);
  img->setDepthRange({300.0f, 500.0f});
  const int starts[3] = {8, 28, 48};
  const float depths[3] = {0.7f, 0.9f, 0.8f};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      img->color(x, y) = glm::vec4(glm::vec3(0.01f * ((x * 7 + y * 3) % 13)), 0.5f);
      for (int v = 0; v < 3; ++v)
        if (x >= starts[v] && x < starts[v] + 6) {
          const float off = std::abs(x - (starts[v] + 2.5f)) / 2.5f;
          img->depth(x, y) = depths[v] + 0.004f * off;
          img->color(x, y) = glm::vec4(glm::vec3(0.8f - 0.02f * (y % 5)), 1.0f);
        }
    }
  return img;
}

struct Net {
  Network net;
  ImageSource& src = static_cast<ImageSource&>(net.add(std::make_unique<ImageSource>(), "src"));
  DepthCrosshair& cross = static_cast<DepthCrosshair&>(net.add(std::make_unique<DepthCrosshair>(), "crosshair"));
  Canvas& canvas = static_cast<Canvas&>(net.add(std::make_unique<Canvas>(), "canvas"));
  Evaluator evaluator{net};
  EvaluationContext ctx;
  explicit Net(std::shared_ptr<const Image> img = threeVessels()) {
    src.image = std::move(img);
    canvas.setSize({W, H});
    net.connect("src.image", "crosshair.image");
    net.connect("crosshair.image", "canvas.image");
  }
  void set(const char* prop, const char* text) {
    auto err = cross.property(prop)->setFromString(text);
    ASSERT_FALSE(err) << *err;
  }
  const Image& evaluate() {
    evaluator.evaluate(ctx);
    return *canvas.image();
  }
  const CrosshairDepths& depths() {
    return *static_cast<const CrosshairDepthsOutport*>(cross.outport("depths"))->data();
  }
};

// Cursor on row 20, column 40 (between the vessels: the vertical line sees
// only background).
constexpr const char* kCursor = "0.6328,0.4270";  // (40.5/64, 20.5/48)

bool onCrosshair(int x, int y, int cx, int cy, int t) {
  return (y >= cy - (t - 1) / 2 && y <= cy + t / 2) || (x >= cx - (t - 1) / 2 && x <= cx + t / 2);
}

}  // namespace

TEST(DepthCrosshair, PositionIsNormalisedAndSetFromTheCommandLineAsXCommaY) {
  Net n;
  n.set("position", kCursor);
  n.evaluate();
  EXPECT_EQ(n.depths().cursorPixel, glm::ivec2(40, 20));
  EXPECT_EQ(DepthCrosshair::pixelOf(0.0f, 64), 0);
  EXPECT_EQ(DepthCrosshair::pixelOf(1.0f, 64), 63);
  EXPECT_EQ(DepthCrosshair::pixelOf(120.0f / 500.0f, 500), 120);
  // Out of range: refused with the range, nothing changed.
  auto err = n.cross.property("position")->setFromString("120,80");
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("outside the range"), std::string::npos) << *err;
}

TEST(DepthCrosshair, RelativeMappingGivesThreeDistinctBandsNearestAtTheGradientStart) {
  Net n;
  n.set("position", kCursor);
  n.set("thickness", "1");
  const Image& out = n.evaluate();
  // The vessels' centre pixels on the cursor row, in depth order 0.7, 0.8, 0.9.
  const float nearR = out.color(10, 20).r, midR = out.color(50, 20).r, farR = out.color(30, 20).r;
  // Each vessel is one distinct depth with a little extent: a third of the
  // gradient each, of which its extent uses half (spread 0.5), stretched so
  // the farthest point is the end: vessel i starts at i / 2.5. Its centre,
  // its nearest point, is that start.
  EXPECT_NEAR(nearR, 1.0f, 1e-5f);   // bright red
  EXPECT_NEAR(midR, 0.6f, 1e-5f);    // dark red
  EXPECT_NEAR(farR, 0.2f, 1e-5f);    // nearly black
  EXPECT_GT(nearR - midR, 0.3f);
  EXPECT_GT(midR - farR, 0.3f);
  for (int x : {10, 30, 50}) EXPECT_EQ(out.color(x, 20).g, 0.0f);
  const auto& d = n.depths();
  ASSERT_EQ(d.bands.size(), 3u);
  EXPECT_TRUE(d.relative);
  // World depths of the bands (nearest pixels are 0.0008 behind 0.7 / 0.9).
  EXPECT_NEAR(d.bands[0].nearestMm, 300.0f + 0.7008f * 200.0f, 1e-2f);
  EXPECT_NEAR(d.bands[2].nearestMm, 300.0f + 0.9008f * 200.0f, 1e-2f);
  EXPECT_NEAR(d.bands[2].farthestMm, 300.0f + 0.904f * 200.0f, 1e-2f);
}

TEST(DepthCrosshair, AbsoluteMappingKeepsTheOrderButGivesNearlyEqualShades) {
  Net n;
  n.set("position", kCursor);
  n.set("mapping", "absolute");
  const Image& out = n.evaluate();
  const float nearR = out.color(10, 20).r, midR = out.color(50, 20).r, farR = out.color(30, 20).r;
  EXPECT_NEAR(nearR, 0.3f, 0.01f);
  EXPECT_NEAR(midR, 0.2f, 0.01f);
  EXPECT_NEAR(farR, 0.1f, 0.01f);
  EXPECT_GT(nearR, midR);
  EXPECT_GT(midR, farR);
}

TEST(DepthCrosshair, EveryPixelOffTheCrossHairIsTheInputByteForByte) {
  for (int thickness : {1, 3, 4}) {
    Net n;
    n.set("position", kCursor);
    n.cross.property("thickness")->fromJson(thickness);
    const Image& out = n.evaluate();
    const Image& in = *n.src.image;
    ASSERT_EQ(out.size(), in.size());
    // Depth is passed on everywhere, bit for bit.
    ASSERT_EQ(std::memcmp(out.depths().data(), in.depths().data(), in.depths().size() * sizeof(float)), 0);
    int changed = 0, on = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (onCrosshair(x, y, 40, 20, thickness)) {
          ++on;
          continue;
        }
        if (std::memcmp(&out.color(x, y), &in.color(x, y), sizeof(glm::vec4)) != 0) ++changed;
      }
    EXPECT_EQ(changed, 0) << "thickness " << thickness;
    EXPECT_EQ(on, thickness * W + thickness * H - thickness * thickness);
    EXPECT_EQ(out.depthRange(), in.depthRange());
  }
}

TEST(DepthCrosshair, EveryCrossHairPixelIsColouredByItsDepthOrMarkedAsBackground) {
  Net n;
  n.set("position", kCursor);
  n.set("gradient", "rainbow");
  n.set("mapping", "absolute");
  const Image& out = n.evaluate();
  const Image& in = *n.src.image;
  const auto rainbow = depth::gradientFunction(depth::Gradient::Rainbow, {});
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!onCrosshair(x, y, 40, 20, 3)) continue;
      const float d = in.depth(x, y);
      if (d < 1.0f) EXPECT_EQ(out.color(x, y), depth::gradientColor(rainbow, d)) << x << "," << y;
      else EXPECT_EQ(out.color(x, y), glm::vec4(0.35f, 0.35f, 0.35f, 1.0f));
    }
  n.set("background", "keep");
  const Image& kept = n.evaluate();
  EXPECT_EQ(kept.color(40, 5), in.color(40, 5));  // background under the vertical line
  EXPECT_EQ(n.depths().backgroundPixels, 3 * H + 3 * W - 9 - 3 * 18);  // 3 vessels x 6 columns x 3 rows hit
}

TEST(DepthCrosshair, TheVerticalLineCountsTooAndTheToleranceMergesNearDepths) {
  auto img = threeVessels();
  // A horizontal vessel at depth 0.705 along rows 30..33: the vertical line
  // (column 40) crosses it; within the tolerance of the 0.7 vessel.
  for (int y = 30; y < 34; ++y)
    for (int x = 0; x < W; ++x) img->depth(x, y) = 0.705f;
  Net n(img);
  n.set("position", kCursor);
  n.evaluate();
  EXPECT_EQ(n.depths().bands.size(), 3u);
  n.set("tolerance", "0.0005");
  n.evaluate();
  EXPECT_GT(n.depths().bands.size(), 3u);
}

TEST(DepthCrosshair, AHoverMoveSetsThePositionAndStopsThere) {
  Net n;
  MouseEvent move(MouseEvent::Action::Move, {16.0f, 36.0f}, {W, H});
  n.canvas.propagateEvent(move);
  EXPECT_TRUE(move.isHandled());
  EXPECT_EQ(n.cross.property("position")->toJson(), nlohmann::json::array({0.25, 0.75}));
  EXPECT_EQ(n.src.mouseEvents, 0);
}

TEST(DepthCrosshair, ButtonDragsTravelOnToTheCameraUpstream) {
  Net n;
  const Camera before = n.src.camera.get();
  MouseEvent press(MouseEvent::Action::Press, {32, 24}, {W, H}, MouseButton::Left);
  MouseEvent drag(MouseEvent::Action::Move, {44, 24}, {W, H}, MouseButton::Left);
  MouseEvent release(MouseEvent::Action::Release, {44, 24}, {W, H}, MouseButton::Left);
  n.canvas.propagateEvent(press);
  n.canvas.propagateEvent(drag);
  n.canvas.propagateEvent(release);
  EXPECT_EQ(n.src.mouseEvents, 3);
  EXPECT_NE(n.src.camera.get().eye, before.eye);
  // The cross-hair follows the mouse during the drag too.
  EXPECT_EQ(n.cross.property("position")->toJson(), nlohmann::json::array({44.0 / W, 0.5}));
  // After the release a hover is the cross-hair's again.
  MouseEvent hover(MouseEvent::Action::Move, {10, 10}, {W, H});
  n.canvas.propagateEvent(hover);
  EXPECT_TRUE(hover.isHandled());
  EXPECT_EQ(n.src.mouseEvents, 3);
  MouseEvent wheel(MouseEvent::Action::Wheel, {10, 10}, {W, H}, MouseButton::None, NoModifier, 1.0f);
  n.canvas.propagateEvent(wheel);
  EXPECT_EQ(n.src.mouseEvents, 4);
}

TEST(DepthCrosshair, AHundredCursorMovesReRunOnlyTheCrossHairAndTheCanvas) {
  Net n;
  n.evaluate();
  ASSERT_EQ(n.src.stats().runCount, 1u);
  for (int i = 0; i < 100; ++i) {
    MouseEvent move(MouseEvent::Action::Move, {float(i % W), float((i * 7) % H)}, {W, H});
    n.canvas.propagateEvent(move);
    auto report = n.evaluator.evaluate(n.ctx);
    ASSERT_EQ(report.ran.size(), 2u) << "move " << i;
    EXPECT_EQ(report.ran[0], &n.cross);
    EXPECT_EQ(report.ran[1], &n.canvas);
  }
  EXPECT_EQ(n.src.stats().runCount, 1u);
  EXPECT_EQ(n.cross.stats().runCount, 101u);
  EXPECT_EQ(n.canvas.stats().runCount, 101u);
}
