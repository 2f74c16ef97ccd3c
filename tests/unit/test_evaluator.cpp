#include <gtest/gtest.h>

#include "test_processors.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "voxflow/plugin/plugin_loader.h"
#include "base/canvas/canvas.h"
#include "standard_modules.h"

using namespace voxflow;
using namespace voxflow::test;

namespace {

// src -> add -> sink, and a branch src -> orphan that no sink needs.
struct Pipeline {
  Network net;
  NumberSource& src = static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "src"));
  NumberSource& other = static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "other"));
  AddNumbers& add = static_cast<AddNumbers&>(net.add(std::make_unique<AddNumbers>(), "add"));
  AddNumbers& orphan = static_cast<AddNumbers&>(net.add(std::make_unique<AddNumbers>(), "orphan"));
  NumberSink& sink = static_cast<NumberSink&>(net.add(std::make_unique<NumberSink>(), "sink"));
  Evaluator evaluator{net};
  EvaluationContext ctx;
  Pipeline() {
    net.connect("src.value", "add.a");
    net.connect("other.value", "add.b");
    net.connect("add.sum", "sink.in");
    net.connect("src.value", "orphan.a");
  }
  std::vector<std::string> evaluate() {
    std::vector<std::string> ids;
    for (auto* p : evaluator.evaluate(ctx).ran) ids.push_back(p->id());
    return ids;
  }
};

using Ids = std::vector<std::string>;

}  // namespace

TEST(Evaluator, OrderPutsProducersBeforeConsumersAndLeavesOutWhatNoSinkNeeds) {
  Pipeline p;
  auto order = p.evaluator.order();
  auto pos = [&](Processor& x) { return std::find(order.begin(), order.end(), &x) - order.begin(); };
  ASSERT_EQ(order.size(), 4u);
  EXPECT_LT(pos(p.src), pos(p.add));
  EXPECT_LT(pos(p.other), pos(p.add));
  EXPECT_LT(pos(p.add), pos(p.sink));
  EXPECT_EQ(std::find(order.begin(), order.end(), &p.orphan), order.end());
}

TEST(Evaluator, RunsEverythingOnceThenNothingWhileUnchanged) {
  Pipeline p;
  p.src.value.set(3);
  p.other.value.set(4);
  auto first = p.evaluate();
  EXPECT_EQ(first.size(), 4u);
  EXPECT_DOUBLE_EQ(p.sink.last, 7.0);
  EXPECT_EQ(p.evaluate(), Ids{});
  EXPECT_EQ(p.src.stats().runCount, 1u);
  EXPECT_EQ(p.sink.stats().runCount, 1u);
}

TEST(Evaluator, AProcessorWithNoSinkDownstreamNeverRuns) {
  Pipeline p;
  p.evaluate();
  p.src.value.set(10);
  p.evaluate();
  EXPECT_EQ(p.orphan.stats().runCount, 0u);
  EXPECT_FALSE(p.orphan.isValid());
}

TEST(Evaluator, APropertyChangeReRunsExactlyTheProcessorsDownstreamOfIt) {
  Pipeline p;
  p.evaluate();
  p.other.value.set(5);
  EXPECT_EQ(p.evaluate(), (Ids{"other", "add", "sink"}));
  EXPECT_EQ(p.src.stats().runCount, 1u);  // upstream of the change: cached
  p.add.offset.set(1.5f);
  EXPECT_EQ(p.evaluate(), (Ids{"add", "sink"}));
  p.sink.label.set("total");
  EXPECT_EQ(p.evaluate(), (Ids{"sink"}));
  EXPECT_DOUBLE_EQ(p.sink.last, 1 + 5 + 1.5);
}

TEST(Evaluator, SettingAnEqualValueInvalidatesNothing) {
  Pipeline p;
  p.evaluate();
  p.src.value.set(p.src.value.get());
  EXPECT_EQ(p.evaluate(), Ids{});
}

TEST(Evaluator, RunStatsCountAndTimeEachRun) {
  Pipeline p;
  p.evaluate();
  p.src.value.set(2);
  p.evaluate();
  EXPECT_EQ(p.src.stats().runCount, 2u);
  EXPECT_EQ(p.add.stats().runCount, 2u);
  EXPECT_GE(p.src.stats().lastRunTime.count(), 0);
  EXPECT_EQ(p.evaluator.evaluationCount(), 2u);
}

TEST(Evaluator, AnExceptionBecomesTheErrorStatusAndDownstreamIsNotReady) {
  Pipeline p;
  p.evaluate();
  p.src.fail.set(true);
  p.evaluate();
  EXPECT_TRUE(p.src.status().isError());
  EXPECT_EQ(p.src.status().toString(), "error: cannot read 'missing.nii': no such file");
  EXPECT_FALSE(p.src.outport("value")->hasData());
  EXPECT_EQ(p.add.status().kind(), ProcessorStatus::Kind::NotReady);
  EXPECT_NE(p.add.status().reason().find("src.value"), std::string::npos) << p.add.status().reason();
  // Not retried until something changes.
  EXPECT_EQ(p.evaluate(), Ids{});
  p.src.fail.set(false);
  p.evaluate();
  EXPECT_TRUE(p.src.status().isReady());
  EXPECT_TRUE(p.sink.status().isReady());
}

TEST(Evaluator, AnUnconnectedInportIsNotReadyWithAReason) {
  Network net;
  auto& add = net.add(std::make_unique<AddNumbers>(), "add");
  auto& sink = net.add(std::make_unique<NumberSink>(), "sink");
  net.connect("add.sum", "sink.in");
  Evaluator ev(net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  EXPECT_EQ(add.status().toString(), "not ready: nothing is connected to inport 'a' (Number)");
  EXPECT_EQ(add.stats().runCount, 0u);
  EXPECT_EQ(sink.stats().runCount, 0u);
  // Connecting a source makes both run at the next evaluation.
  net.add(std::make_unique<NumberSource>(), "src");
  net.connect("src.value", "add.a");
  ev.evaluate(ctx);
  EXPECT_EQ(sink.stats().runCount, 1u);
}

TEST(Evaluator, DisconnectingReRunsTheConsumer) {
  Pipeline p;
  p.evaluate();
  p.net.disconnect(*p.other.outport("value"), *p.add.inport("b"));
  EXPECT_EQ(p.evaluate(), (Ids{"add", "sink"}));
  EXPECT_DOUBLE_EQ(p.sink.last, 1.0);
}

TEST(Evaluator, MultiInportSeesAllItsConnections) {
  Network net;
  auto& x = static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "x"));
  net.add(std::make_unique<NumberSource>(), "y");
  net.add(std::make_unique<SumAll>(), "sum");
  auto& sink = static_cast<NumberSink&>(net.add(std::make_unique<NumberSink>(), "sink"));
  x.value.set(5);
  net.connect("x.value", "sum.in");
  net.connect("y.value", "sum.in");
  net.connect("sum.sum", "sink.in");
  Evaluator ev(net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  EXPECT_DOUBLE_EQ(sink.last, 6.0);
}

TEST(Evaluator, RenderSizesTravelFromTheCanvasUpstreamAndAChangeReRunsTheProducer) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  registerStandardModules(loader, registryModules);
  Network net;
  auto& background = net.add(registry.create("Background"), "background");
  auto& canvas = net.add(registry.create("Canvas"), "canvas");
  net.connect("background.image", "canvas.image");
  ASSERT_FALSE(canvas.property("size")->fromJson({100, 80}));
  Evaluator ev(net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  EXPECT_EQ(background.outport("image")->requestedSize(), glm::ivec2(100, 80));
  auto image = static_cast<Canvas&>(canvas).image();
  ASSERT_TRUE(image);
  EXPECT_EQ(image->size(), glm::ivec2(100, 80));
  EXPECT_TRUE(ev.evaluate(ctx).ran.empty());
  ASSERT_FALSE(canvas.property("size")->fromJson({64, 32}));
  auto ran = ev.evaluate(ctx).ran;
  ASSERT_EQ(ran.size(), 2u);
  EXPECT_EQ(ran[0]->id(), "background");
  EXPECT_EQ(static_cast<Canvas&>(canvas).image()->size(), glm::ivec2(64, 32));
}
