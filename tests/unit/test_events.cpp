#include <gtest/gtest.h>

#include "test_processors.h"
#include "voxflow/graph/network.h"

using namespace voxflow;
using namespace voxflow::test;

namespace {
MouseEvent click(glm::vec2 p) { return MouseEvent(MouseEvent::Action::Press, p, {100, 100}); }
}  // namespace

TEST(Events, AMouseEventAtTheSinkTravelsUpstreamThroughInports) {
  Network net;
  auto& far = static_cast<ClickCounter&>(net.add(std::make_unique<ClickCounter>(), "far"));
  auto& near = static_cast<ClickCounter&>(net.add(std::make_unique<ClickCounter>(), "near"));
  auto& sink = net.add(std::make_unique<NumberSink>(), "sink");
  auto& unrelated = static_cast<ClickCounter&>(net.add(std::make_unique<ClickCounter>(), "unrelated"));
  net.connect("far.value", "near.in");
  net.connect("near.value", "sink.in");
  auto e = click({10, 20});
  sink.propagateEvent(e);
  EXPECT_EQ(near.clicks, 1);
  EXPECT_EQ(far.clicks, 1);
  EXPECT_EQ(far.lastPosition, glm::vec2(10, 20));
  EXPECT_EQ(unrelated.clicks, 0);
}

TEST(Events, AHandledEventStopsTravelling) {
  Network net;
  auto& far = static_cast<ClickCounter&>(net.add(std::make_unique<ClickCounter>(), "far"));
  auto& near = static_cast<ClickCounter&>(net.add(std::make_unique<ClickCounter>(), "near"));
  auto& sink = net.add(std::make_unique<NumberSink>(), "sink");
  net.connect("far.value", "near.in");
  net.connect("near.value", "sink.in");
  near.consume.set(true);
  auto e = click({1, 1});
  sink.propagateEvent(e);
  EXPECT_TRUE(e.isHandled());
  EXPECT_EQ(near.clicks, 1);
  EXPECT_EQ(far.clicks, 0);
}

TEST(Events, ADiamondDeliversOncePerProcessor) {
  Network net;
  auto& top = static_cast<ClickCounter&>(net.add(std::make_unique<ClickCounter>(), "top"));
  net.add(std::make_unique<AddNumbers>(), "left");
  net.add(std::make_unique<AddNumbers>(), "right");
  net.add(std::make_unique<SumAll>(), "join");
  auto& sink = net.add(std::make_unique<NumberSink>(), "sink");
  net.connect("top.value", "left.a");
  net.connect("top.value", "right.a");
  net.connect("left.sum", "join.in");
  net.connect("right.sum", "join.in");
  net.connect("join.sum", "sink.in");
  auto e = click({5, 5});
  sink.propagateEvent(e);
  EXPECT_EQ(top.clicks, 1);
}

TEST(Events, ADragReachesTheCameraTrackballUpstream) {
  Network net;
  auto& view = static_cast<ClickCounter&>(net.add(std::make_unique<ClickCounter>(), "view"));
  auto& sink = net.add(std::make_unique<NumberSink>(), "sink");
  net.connect("view.value", "sink.in");
  const Camera before = view.camera.get();
  MouseEvent press(MouseEvent::Action::Press, {50, 50}, {100, 100}, MouseButton::Left);
  MouseEvent move(MouseEvent::Action::Move, {70, 50}, {100, 100}, MouseButton::Left);
  MouseEvent release(MouseEvent::Action::Release, {70, 50}, {100, 100}, MouseButton::Left);
  sink.propagateEvent(press);
  sink.propagateEvent(move);
  sink.propagateEvent(release);
  EXPECT_TRUE(move.isHandled());
  const Camera after = view.camera.get();
  EXPECT_NE(after.eye, before.eye);
  // A rotation about the centre keeps the distance.
  EXPECT_NEAR(glm::length(after.eye - after.center), glm::length(before.eye - before.center), 1e-3f);
  MouseEvent wheel(MouseEvent::Action::Wheel, {50, 50}, {100, 100}, MouseButton::None, NoModifier, 1.0f);
  sink.propagateEvent(wheel);
  EXPECT_LT(glm::length(view.camera.get().eye - view.camera.get().center), glm::length(after.eye - after.center));
}
