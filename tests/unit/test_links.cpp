#include <gtest/gtest.h>

#include "test_processors.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"

using namespace voxflow;
using namespace voxflow::test;

namespace {
struct Three {
  Network net;
  NumberSource& a = static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "a"));
  NumberSource& b = static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "b"));
  NumberSource& c = static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "c"));
};
}  // namespace

TEST(Links, OneWayLinkCopiesFromSourceOnly) {
  Three t;
  t.a.value.set(7);
  t.net.addLink({{"a", "value"}, {"b", "value"}, false});
  EXPECT_EQ(t.b.value.get(), 7);  // synchronised when made
  t.a.value.set(9);
  EXPECT_EQ(t.b.value.get(), 9);
  t.b.value.set(2);
  EXPECT_EQ(t.a.value.get(), 9);
}

TEST(Links, BidirectionalLinkCopiesBothWays) {
  Three t;
  t.net.addLink({{"a", "value"}, {"b", "value"}, true});
  t.b.value.set(-4);
  EXPECT_EQ(t.a.value.get(), -4);
  t.a.value.set(12);
  EXPECT_EQ(t.b.value.get(), 12);
}

TEST(Links, ACycleOfLinksTerminatesAndReachesEveryone) {
  Three t;
  t.net.addLink({{"a", "value"}, {"b", "value"}, true});
  t.net.addLink({{"b", "value"}, {"c", "value"}, true});
  t.net.addLink({{"c", "value"}, {"a", "value"}, false});
  t.c.value.set(33);
  EXPECT_EQ(t.a.value.get(), 33);
  EXPECT_EQ(t.b.value.get(), 33);
  t.a.value.set(-1);
  EXPECT_EQ(t.b.value.get(), -1);
  EXPECT_EQ(t.c.value.get(), -1);
}

TEST(Links, CameraToCameraLinksLinkedViews) {
  Network net;
  auto& left = static_cast<ClickCounter&>(net.add(std::make_unique<ClickCounter>(), "left"));
  auto& right = static_cast<ClickCounter&>(net.add(std::make_unique<ClickCounter>(), "right"));
  net.addLink({{"left", "camera"}, {"right", "camera"}, true});
  left.camera.zoom(0.5f);
  EXPECT_EQ(right.camera.get(), left.camera.get());
  right.camera.rotate({0.5f, 0.5f}, {0.6f, 0.5f});
  EXPECT_EQ(right.camera.get(), left.camera.get());
  EXPECT_NE(left.camera.get(), Camera{});
}

TEST(Links, LinkedChangeInvalidatesTheTargetProcessor) {
  Three t;
  auto& sink = t.net.add(std::make_unique<NumberSink>(), "sink");
  t.net.connect("b.value", "sink.in");
  t.net.addLink({{"a", "value"}, {"b", "value"}, false});
  Evaluator ev(t.net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  EXPECT_EQ(ev.evaluate(ctx).ran.size(), 0u);
  t.a.value.set(42);
  auto ran = ev.evaluate(ctx).ran;
  ASSERT_EQ(ran.size(), 2u);
  EXPECT_EQ(ran[0]->id(), "b");
  EXPECT_DOUBLE_EQ(static_cast<NumberSink&>(sink).last, 42.0);
}

TEST(Links, RefusesUnknownSelfAndMismatchedLinks) {
  Three t;
  EXPECT_THROW(t.net.addLink({{"a", "value"}, {"a", "value"}, false}), NetworkError);
  EXPECT_THROW(t.net.addLink({{"a", "nope"}, {"b", "value"}, false}), NetworkError);
  try {
    t.net.addLink({{"a", "value"}, {"b", "mode"}, false});
    FAIL();
  } catch (const NetworkError& e) {
    EXPECT_NE(std::string(e.what()).find("a.value (int)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("b.mode (option)"), std::string::npos) << e.what();
  }
  t.net.addLink({{"a", "value"}, {"b", "value"}, false});
  EXPECT_THROW(t.net.addLink({{"b", "value"}, {"a", "value"}, false}), NetworkError);  // already linked
}
