// MotionEdges on CPU slices: the one-node pattern equals the hand-wired
// network of selectors, slice renderers, EdgeDetects and Compositors pixel
// for pixel, and rebuilds its internal network only when N, M or the
// renderer change.
#include <gtest/gtest.h>

#include "perception/motion_edges/motion_edges.h"
#include "volume/slice_renderer/slice_renderer.h"
#include "perception/tests/unit/test_motion_helpers.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/event.h"

using namespace voxflow;
using namespace voxflow::motion_test;

namespace {

const nlohmann::json kTf = nlohmann::json::array({{{"pos", 0.0}, {"color", {0, 0, 0, 0}}},
                                                  {{"pos", 0.45}, {"color", {0, 0, 0, 0}}},
                                                  {{"pos", 0.55}, {"color", {0.9, 0.85, 0.8, 1}}},
                                                  {{"pos", 1.0}, {"color", {1, 1, 1, 1}}}});

std::string slices(Network& net, int offset) {
  const std::string id = "render_" + offsetId(offset);
  add<SliceRenderer>(net, id);
  set(net, id + ".position", 0.4);
  set(net, id + ".transfer_function", kTf);
  return id;
}

}  // namespace

TEST(MotionEdgesNode, EqualsTheHandWiredNetworkForBothCompositions) {
  for (bool mask : {true, false}) {
    Network net;
    add<VolumeSource>(net, "source");
    set(net, "source.phantom_size", 64);
    EdgePattern p;
    p.mask = mask;
    p.current = 2;
    const std::string hand = buildEdgePattern(net, "source.sequence", p, slices);
    auto& c1 = add<Canvas>(net, "canvas1");
    net.connect(hand + ".image", "canvas1.image");
    auto& motion = add<MotionEdges>(net, "motion");
    auto& c2 = add<Canvas>(net, "canvas2");
    net.connect("source.sequence", "motion.sequence");
    net.connect("motion.image", "canvas2.image");
    c1.setSize({160, 160});
    c2.setSize({160, 160});
    set(net, "motion.renderer", "slice");
    set(net, "motion.position", 0.4);  // the inner SliceRenderer's own property
    set(net, "motion.transfer_function", kTf);
    set(net, "motion.current", 2);
    set(net, "motion.compose", mask ? "mask" : "blend");
    Evaluator ev(net);
    EvaluationContext ctx;
    ev.evaluate(ctx);
    ASSERT_TRUE(c1.image());
    ASSERT_TRUE(c2.image()) << motion.status().toString();
    EXPECT_EQ(c1.image()->colors(), c2.image()->colors()) << (mask ? "mask" : "blend");
    EXPECT_EQ(c1.image()->depths(), c2.image()->depths());
    int edges = 0;
    for (const auto& px : c2.image()->colors()) edges += px.b > px.r + 0.2f || px.g > px.b + 0.3f;
    EXPECT_GT(edges, 200);  // cold and warm edges show

    // The same current time moves both.
    set(net, "select_0.current", 4);
    set(net, "motion.current", 4);
    ev.evaluate(ctx);
    EXPECT_EQ(c1.image()->colors(), c2.image()->colors());
    EXPECT_EQ(motion.buildCount(), 1);
  }
}

TEST(MotionEdgesNode, RebuildsOnlyForStructureAndReportsInternalFailures) {
  Network net;
  add<VolumeSource>(net, "source");
  set(net, "source.phantom_size", 32);
  auto& motion = add<MotionEdges>(net, "motion");
  auto& canvas = add<Canvas>(net, "canvas");
  net.connect("source.sequence", "motion.sequence");
  net.connect("motion.image", "canvas.image");
  canvas.setSize({64, 64});
  set(net, "motion.renderer", "slice");
  Evaluator ev(net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  ASSERT_TRUE(canvas.image()) << motion.status().toString();
  EXPECT_EQ(motion.buildCount(), 1);
  // in-sequence, in-clip, in-geometry, 7 selectors, render_0 and slice_0
  // plus 6 offset renderers, 6 edge detectors, 5 stacks, compose, out-image.
  EXPECT_EQ(motion.internalNetwork()->processors().size(), 3u + 7 + 8 + 6 + 5 + 1 + 1);
  set(net, "motion.thickness", 5.0f);
  set(net, "motion.compose", "blend");
  ev.evaluate(ctx);
  EXPECT_EQ(motion.buildCount(), 1);
  set(net, "motion.preceding", 0);
  set(net, "motion.succeeding", 0);
  ev.evaluate(ctx);
  EXPECT_EQ(motion.buildCount(), 2);
  ASSERT_TRUE(canvas.image());  // just the current slice
  EXPECT_EQ(motion.internalNetwork()->find("compose"), nullptr);
  // The ray caster needs GL: without it, MotionEdges says why.
  set(net, "motion.renderer", "raycaster");
  ev.evaluate(ctx);
  EXPECT_FALSE(motion.outport("image")->hasData());
  EXPECT_NE(motion.status().toString().find("OpenGL"), std::string::npos) << motion.status().toString();
}

TEST(MotionEdgesNode, ACtrlDragOnTheCanvasDrawsTheEdgeRegionAndACtrlClickClearsIt) {
  Network net;
  add<VolumeSource>(net, "source");
  set(net, "source.phantom_size", 64);
  auto& motion = add<MotionEdges>(net, "motion");
  auto& canvas = add<Canvas>(net, "canvas");
  net.connect("source.sequence", "motion.sequence");
  net.connect("motion.image", "canvas.image");
  canvas.setSize({160, 160});
  set(net, "motion.renderer", "slice");
  set(net, "motion.position", 0.4);
  set(net, "motion.transfer_function", kTf);
  set(net, "motion.current", 2);
  Evaluator ev(net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  ASSERT_TRUE(canvas.image()) << motion.status().toString();
  auto isEdge = [](glm::vec4 px) { return px.b > px.r + 0.2f || px.g > px.b + 0.3f; };
  const Image whole = *canvas.image();
  // The box 40..119 (x) by 60..99 (y): a strip through the heart's middle.
  const glm::ivec4 box(40, 60, 120, 100);
  auto inBox = [&](int x, int y) { return x >= box.x && y >= box.y && x < box.z && y < box.w; };
  int outsideBefore = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) outsideBefore += !inBox(x, y) && isEdge(whole.color(x, y));
  ASSERT_GT(outsideBefore, 50);  // so the cut below can be seen

  const unsigned ctrl = Control;
  MouseEvent press(MouseEvent::Action::Press, {40, 60}, {160, 160}, MouseButton::Left, ctrl);
  MouseEvent drag(MouseEvent::Action::Move, {90, 80}, {160, 160}, MouseButton::Left, ctrl);
  MouseEvent release(MouseEvent::Action::Release, {120, 100}, {160, 160}, MouseButton::Left, ctrl);
  for (MouseEvent* e : {&press, &drag, &release}) {
    canvas.propagateEvent(*e);
    EXPECT_TRUE(e->isHandled());
  }
  const auto region = static_cast<Vec4Property*>(motion.property("edge_region"))->get();
  EXPECT_EQ(region, glm::vec4(0.25f, 0.375f, 0.75f, 0.625f));
  ev.evaluate(ctx);
  const Image cut = *canvas.image();
  EXPECT_EQ(motion.buildCount(), 1);  // the region is edge look, not structure
  int inside = 0, outside = 0, frame = 0;
  const glm::vec4 grey(0.55f, 0.55f, 0.55f, 1.0f);
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) {
      const glm::vec4 px = cut.color(x, y);
      const bool onFrame = (x == box.x - 1 || x == box.z) ? (y >= box.y - 1 && y <= box.w)
                           : (y == box.y - 1 || y == box.w) && x >= box.x - 1 && x <= box.z;
      if (onFrame) {
        frame += px == grey;
        continue;
      }
      if (!isEdge(px)) continue;
      ++(inBox(x, y) ? inside : outside);
      EXPECT_TRUE(inBox(x, y)) << x << "," << y;
    }
  EXPECT_EQ(outside, 0);
  EXPECT_GT(inside, 50);
  EXPECT_EQ(frame, 2 * (box.z - box.x + 2) + 2 * (box.w - box.y));  // the whole frame, one pixel outside the box

  // A Ctrl click clears it: the picture is the uncut one again.
  MouseEvent click(MouseEvent::Action::Press, {70, 70}, {160, 160}, MouseButton::Left, ctrl);
  MouseEvent up(MouseEvent::Action::Release, {70, 70}, {160, 160}, MouseButton::Left, ctrl);
  canvas.propagateEvent(click);
  canvas.propagateEvent(up);
  ev.evaluate(ctx);
  EXPECT_EQ(canvas.image()->colors(), whole.colors());

  // Without Ctrl a drag is the camera's (the slice renderer's is unaffected).
  MouseEvent plain(MouseEvent::Action::Press, {40, 60}, {160, 160}, MouseButton::Left);
  MouseEvent plainUp(MouseEvent::Action::Release, {120, 100}, {160, 160}, MouseButton::Left);
  canvas.propagateEvent(plain);
  canvas.propagateEvent(plainUp);
  EXPECT_EQ(static_cast<Vec4Property*>(motion.property("edge_region"))->get(), glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
}
