// SplitView without a renderer: layout, requested sizes, the derived side
// camera and cutting plane, event routing and laziness. (With ray casting on
// the vessel phantom: tests/gl/test_depth_split_view_vessels.cpp.)
#include <gtest/gtest.h>

#include "base/canvas/canvas.h"
#include "perception/depth_crosshair/depth_crosshair.h"
#include "perception/depth_legend/depth_legend.h"
#include "perception/split_view/split_view.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/event.h"
#include "voxflow/graph/network.h"
#include "voxflow/ports/volume_port.h"

using namespace voxflow;

namespace {

// A stand-in renderer: an image of the requested size in one colour, with
// a camera (trackball) and a clip plane, recording the mouse events it gets.
class FakeRenderer : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"TestFakeRenderer", "Fake Renderer", "Test", "Emits an image."};
  FakeRenderer() : Processor(processorInfo) {
    addPort(volume);
    addPort(out);
    addProperty(camera);
    addProperty(clipPlane);
  }
  VolumeInport volume{"volume", "unused", /*optional=*/true};
  ImageOutport out{"image"};
  CameraProperty camera{"camera", "Camera"};
  Vec4Property clipPlane{"clip_plane", "Clip plane", {0, 0, 1, 0}, {-1, -1, -1, -1e6f}, {1, 1, 1, 1e6f}};
  glm::vec4 color{1.0f};
  float depth = 0.5f;
  glm::vec2 depthRange{300.0f, 500.0f};
  std::vector<MouseEvent> events;

 protected:
  void process(EvaluationContext&) override {
    auto img = std::make_shared<Image>(out.requestedSize().x, out.requestedSize().y, color, depth);
    img->setDepthRange(depthRange);
    out.setData(img);
  }
  void handleEvent(Event& e) override {
    if (auto* m = dynamic_cast<MouseEvent*>(&e)) events.push_back(*m);
    Processor::handleEvent(e);
  }
};

struct Net {
  Network net;
  FakeRenderer& front = static_cast<FakeRenderer&>(net.add(std::make_unique<FakeRenderer>(), "front"));
  SplitView& split = static_cast<SplitView&>(
      net.add(std::make_unique<SplitView>(std::make_unique<FakeRenderer>()), "split"));
  // The side renderer is inside the split view, which derives its camera and plane.
  FakeRenderer& side = static_cast<FakeRenderer&>(*split.inner().find("side"));
  Canvas& canvas = static_cast<Canvas&>(net.add(std::make_unique<Canvas>(), "canvas"));
  Evaluator evaluator{net};
  EvaluationContext ctx;
  Net(glm::ivec2 size = {200, 100}) {
    front.color = {0.2f, 0.2f, 0.2f, 1.0f};
    side.color = {0.4f, 0.4f, 0.4f, 1.0f};
    canvas.setSize(size);
    net.connect("front.image", "split.front");
    net.connect("split.image", "canvas.image");
    net.addLink({{"front", "camera"}, {"split", "camera"}, true});
  }
  const Image& evaluate() {
    evaluator.evaluate(ctx);
    return *canvas.image();
  }
  glm::vec4 plane() const { return static_cast<const Vec4Property*>(side.property("clip_plane"))->get(); }
};

void expectNear(glm::vec3 a, glm::vec3 b, float eps = 1e-3f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

MouseEvent mouse(MouseEvent::Action a, glm::vec2 p, MouseButton b = MouseButton::None) {
  return MouseEvent(a, p, {200, 100}, b);
}

}  // namespace

TEST(SplitView, EachViewIsAskedForHalfTheWidthAndTheOutputIsBothSideBySide) {
  Net n({201, 100});
  const Image& out = n.evaluate();
  EXPECT_EQ(n.front.out.requestedSize(), glm::ivec2(100, 100));
  EXPECT_EQ(n.side.out.requestedSize(), glm::ivec2(101, 100));
  ASSERT_EQ(out.size(), glm::ivec2(201, 100));
  // Away from the lines: the front on the left, the side on the right.
  EXPECT_EQ(out.color(10, 10), n.front.color);
  EXPECT_EQ(out.color(150, 10), n.side.color);
  EXPECT_FLOAT_EQ(out.depth(10, 10), 0.5f);
}

TEST(SplitView, TheSideCameraIsTheFrontCameraTurnedNinetyDegreesAboutUpThroughTheFocus) {
  Camera front;  // eye (0,0,400) looking at the origin, up +y
  Camera side = SplitView::sideCamera(front);
  expectNear(side.eye, {400, 0, 0});  // on the front view's right
  expectNear(side.center, front.center);
  expectNear(side.up, {0, 1, 0});
  EXPECT_EQ(side.fovY, front.fovY);
  // Any camera: same focus and distance, view direction perpendicular, the
  // eye on the front view's right.
  front.eye = {100, 250, -200};
  front.center = {10, 20, 30};
  front.up = {0, 0, 1};
  side = SplitView::sideCamera(front);
  EXPECT_NEAR(glm::length(side.eye - side.center), glm::length(front.eye - front.center), 1e-3f);
  EXPECT_NEAR(glm::dot(side.forward(), front.forward()), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(-side.forward(), front.right()), 1.0f, 1e-5f);
}

TEST(SplitView, TheCuttingPlaneContainsTheEyeTheCursorRayAndUpAndKeepsTheLeftPart) {
  Camera cam;
  glm::vec4 p = SplitView::cuttingPlane(cam, {0.5f, 0.5f}, 1.0f);
  expectNear(glm::vec3(p), {-1, 0, 0}, 1e-5f);
  EXPECT_NEAR(p.w, 0.0f, 1e-4f);
  for (glm::vec2 c : {glm::vec2(0.2f, 0.3f), glm::vec2(0.8f, 0.9f)}) {
    p = SplitView::cuttingPlane(cam, c, 1.5f);
    const glm::vec3 n(p);
    const glm::vec3 ray = cam.rayDirection(c, 1.5f);
    auto side = [&](glm::vec3 x) { return glm::dot(n, x) - p.w; };
    EXPECT_NEAR(side(cam.eye), 0.0f, 1e-3f);
    EXPECT_NEAR(side(cam.eye + 300.0f * ray), 0.0f, 1e-2f);
    EXPECT_NEAR(side(cam.eye + 300.0f * ray + 50.0f * cam.up), 0.0f, 1e-2f);
    // Left of the ray in the image is kept (>= 0), right of it cut (< 0).
    EXPECT_GT(side(cam.eye + 300.0f * cam.rayDirection(c - glm::vec2(0.05f, 0.0f), 1.5f)), 0.0f);
    EXPECT_LT(side(cam.eye + 300.0f * cam.rayDirection(c + glm::vec2(0.05f, 0.0f), 1.5f)), 0.0f);
  }
}

TEST(SplitView, AHoverOverTheFrontViewSetsTheCursorAndTheCutButNotTheFrontRenderer) {
  Net n;
  n.evaluate();
  auto move = mouse(MouseEvent::Action::Move, {25, 40});
  n.canvas.propagateEvent(move);
  EXPECT_TRUE(move.isHandled());
  EXPECT_EQ(n.split.cursor(), glm::vec2(0.25f, 0.4f));
  EXPECT_TRUE(n.front.events.empty());
  auto report = n.evaluator.evaluate(n.ctx);
  std::vector<std::string> ran;
  for (auto* p : report.ran) ran.push_back(p->id());
  EXPECT_EQ(ran, (std::vector<std::string>{"split", "canvas"}));
  EXPECT_EQ(n.side.stats().runCount, 2u);  // inside the split view
  // The side renderer got the plane through the new cursor (aspect 100/100).
  const glm::vec4 expected = SplitView::cuttingPlane(n.front.camera.get(), {0.25f, 0.4f}, 1.0f);
  EXPECT_EQ(n.plane(), expected);
  // Over the side view: only the height changes (the line is shared).
  auto right = mouse(MouseEvent::Action::Move, {170, 80});
  n.canvas.propagateEvent(right);
  EXPECT_TRUE(right.isHandled());
  EXPECT_EQ(n.split.cursor(), glm::vec2(0.25f, 0.8f));
}

TEST(SplitView, AHundredCursorMovesNeverReRunTheFrontRenderer) {
  Net n;
  n.evaluate();
  glm::vec4 last = n.plane();
  int planeChanges = 0;
  for (int i = 0; i < 100; ++i) {
    auto move = mouse(MouseEvent::Action::Move, {float(1 + i % 98), float(10 + i % 80)});
    n.canvas.propagateEvent(move);
    n.evaluator.evaluate(n.ctx);
    if (n.plane() != last) ++planeChanges;
    last = n.plane();
  }
  EXPECT_EQ(n.front.stats().runCount, 1u);
  EXPECT_EQ(n.side.stats().runCount, 101u);
  EXPECT_EQ(n.split.stats().runCount, 101u);
  EXPECT_EQ(planeChanges, 100);
}

TEST(SplitView, FrontViewDragsGoUpstreamInFrontViewCoordinatesAndTurnBothCameras) {
  Net n;
  n.evaluate();
  const Camera before = n.front.camera.get();
  auto press = mouse(MouseEvent::Action::Press, {50, 50}, MouseButton::Left);
  auto drag = mouse(MouseEvent::Action::Move, {70, 50}, MouseButton::Left);
  auto past = mouse(MouseEvent::Action::Move, {120, 50}, MouseButton::Left);  // past the middle
  auto release = mouse(MouseEvent::Action::Release, {120, 50}, MouseButton::Left);
  for (auto* e : {&press, &drag, &past, &release}) n.canvas.propagateEvent(*e);
  ASSERT_EQ(n.front.events.size(), 4u);
  EXPECT_EQ(n.front.events[1].position(), glm::vec2(70, 50));
  EXPECT_EQ(n.front.events[1].viewSize(), glm::ivec2(100, 100));
  EXPECT_EQ(n.front.events[2].position(), glm::vec2(120, 50));  // still the front's frame
  EXPECT_TRUE(n.side.events.empty());
  EXPECT_NE(n.front.camera.get().eye, before.eye);
  EXPECT_EQ(n.split.cursor(), glm::vec2(0.5f, 0.5f));  // drags do not move the cut here
  // Linked both ways: the split view's camera followed; the side camera
  // follows at the next evaluation, and both renderers re-run.
  EXPECT_EQ(static_cast<CameraProperty*>(n.split.property("camera"))->get(), n.front.camera.get());
  n.evaluate();
  EXPECT_EQ(n.side.camera.get(), SplitView::sideCamera(n.front.camera.get()));
  EXPECT_EQ(n.front.stats().runCount, 2u);
  EXPECT_EQ(n.side.stats().runCount, 2u);
}

TEST(SplitView, SideViewDragsTurnTheLinkedCameraWithoutGoingUpstream) {
  Net n;
  n.evaluate();
  const Camera before = n.front.camera.get();
  auto press = mouse(MouseEvent::Action::Press, {150, 50}, MouseButton::Left);
  auto drag = mouse(MouseEvent::Action::Move, {170, 50}, MouseButton::Left);
  auto release = mouse(MouseEvent::Action::Release, {170, 50}, MouseButton::Left);
  for (auto* e : {&press, &drag, &release}) {
    n.canvas.propagateEvent(*e);
    EXPECT_TRUE(e->isHandled());
  }
  EXPECT_TRUE(n.front.events.empty());
  EXPECT_TRUE(n.side.events.empty());
  // The same turn as the front trackball makes for that drag in a 100 x 100 view.
  CameraProperty reference{"reference", "Reference", before};
  reference.rotate({0.5f, 0.5f}, {0.7f, 0.5f});
  EXPECT_EQ(n.front.camera.get(), reference.get());
  n.evaluate();
  EXPECT_EQ(n.side.camera.get(), SplitView::sideCamera(n.front.camera.get()));
  // The wheel over the side view zooms the front camera.
  MouseEvent wheel(MouseEvent::Action::Wheel, {150, 50}, {200, 100}, MouseButton::None, NoModifier, 1.0f);
  n.canvas.propagateEvent(wheel);
  EXPECT_LT(glm::length(n.front.camera.get().eye - n.front.camera.get().center),
            glm::length(before.eye - before.center));
}

TEST(SplitView, TheHorizontalLineContinuesThroughTheSideView) {
  Net n;
  n.split.setCursor({0.3f, 0.205f});  // row 20, front column 30
  auto* thickness = n.split.property("line_thickness");
  ASSERT_FALSE(thickness->fromJson(1));
  const Image& out = n.evaluate();
  const glm::vec4 line(0.85f, 0.85f, 0.85f, 1.0f);
  for (int x = 0; x < 200; ++x) {
    if (x == 99 || x == 100) continue;  // the separator
    EXPECT_EQ(out.color(x, 20), line) << x;
  }
  EXPECT_EQ(out.color(30, 70), line);              // the vertical line, front only
  EXPECT_EQ(out.color(130, 70), n.side.color);     // not in the side view
  ASSERT_FALSE(n.split.property("crosshair")->fromJson(false));
  const Image& plain = n.evaluate();
  EXPECT_EQ(plain.color(30, 70), n.front.color);
  EXPECT_EQ(plain.color(10, 20), n.front.color);   // no front line either
  EXPECT_EQ(plain.color(150, 20), line);           // the continuation stays
}

TEST(SplitView, TheSideDepthIsExpressedInTheFrontDepthRange) {
  Net n;
  n.side.depthRange = {200.0f, 600.0f};
  n.side.depth = 0.5f;  // 400 mm
  const Image& out = n.evaluate();
  EXPECT_EQ(out.depthRange(), glm::vec2(300.0f, 500.0f));
  EXPECT_NEAR(out.depth(150, 60), 0.5f, 1e-6f);
}

TEST(SplitView, WithACrossHairAndALegendTheFrontRendererIsStillAskedForHalfTheWidth) {
  // front -> crosshair -> split.front; split -> legend <- crosshair.depths;
  // legend -> canvas: the depths port must not carry the legend's full size
  // up to the front renderer.
  Network net;
  auto& front = static_cast<FakeRenderer&>(net.add(std::make_unique<FakeRenderer>(), "front"));
  net.add(std::make_unique<DepthCrosshair>(), "crosshair");
  auto& split = static_cast<SplitView&>(net.add(std::make_unique<SplitView>(std::make_unique<FakeRenderer>()), "split"));
  auto& side = static_cast<FakeRenderer&>(*split.inner().find("side"));
  net.add(std::make_unique<DepthLegend>(), "legend");
  auto& canvas = static_cast<Canvas&>(net.add(std::make_unique<Canvas>(), "canvas"));
  canvas.setSize({300, 120});
  net.connect("front.image", "crosshair.image");
  net.connect("crosshair.image", "split.front");
  net.connect("split.image", "legend.image");
  net.connect("crosshair.depths", "legend.depths");
  net.connect("legend.image", "canvas.image");
  net.addLink({{"split", "cursor"}, {"crosshair", "position"}, true});
  Evaluator evaluator(net);
  EvaluationContext ctx;
  evaluator.evaluate(ctx);
  EXPECT_EQ(front.out.requestedSize(), glm::ivec2(150, 120));
  EXPECT_EQ(side.out.requestedSize(), glm::ivec2(150, 120));
  ASSERT_TRUE(canvas.image());
  EXPECT_EQ(canvas.image()->size(), glm::ivec2(300, 120));
  // A hover over the front view moves the cut and, through the link, the
  // cross-hair; the front renderer stays valid.
  MouseEvent move(MouseEvent::Action::Move, {60, 30}, {300, 120});
  canvas.propagateEvent(move);
  EXPECT_TRUE(move.isHandled());
  EXPECT_EQ(static_cast<Vec2Property*>(net.find("crosshair")->property("position"))->get(), glm::vec2(0.4f, 0.25f));
  auto report = evaluator.evaluate(ctx);
  for (auto* p : report.ran) EXPECT_NE(p, &front);
  EXPECT_EQ(front.stats().runCount, 1u);
  EXPECT_EQ(side.stats().runCount, 2u);
}
