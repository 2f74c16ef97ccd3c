// Derived properties (computed in the evaluator's derived stage, read-only,
// never saved, only link sources, never written upstream) and time as a
// concept of the network (what drives it, saved with the workspace).
#include <gtest/gtest.h>

#include "test_processors.h"
#include "volume/time_step_selector/time_step_selector.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/workspace/workspace.h"
#include "volume/volume_source/volume_source.h"

using namespace voxflow;
using namespace voxflow::test;

namespace {

// Passes a number on, and derives `twice` = 2 * factor in the derived stage.
class Doubler : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"TestDoubler", "Doubler", "Test", "Derives twice its factor."};
  Doubler() : Processor(processorInfo) {
    addPort(in);
    addPort(out);
    addProperty(factor);
    addProperty(twice);
    twice.setDerived();
  }
  void updateDerived() override { twice.set(2.0f * static_cast<float>(factor.get())); }
  DataInport<Number> in{"in"};
  DataOutport<Number> out{"out"};
  IntProperty factor{"factor", "Factor", 1, -100, 100};
  FloatProperty twice{"twice", "Twice (derived)", 2.0f, -200.0f, 200.0f};

 protected:
  void process(EvaluationContext&) override { out.setData(in.data()); }
};

struct Net {
  ProcessorRegistry registry;
  Network net;
  Net() {
    registerTestProcessors(registry);
    registry.add<Doubler>();
    net.add(std::make_unique<NumberSource>(), "up");      // upstream of the doubler
    net.add(std::make_unique<Doubler>(), "doubler");
    net.add(std::make_unique<AddNumbers>(), "down");      // downstream of it
    net.add(std::make_unique<NumberSink>(), "sink");
    net.add(std::make_unique<NumberSource>(), "aside");   // neither
    net.connect("up.value", "doubler.in");
    net.connect("doubler.out", "down.a");
    net.connect("down.sum", "sink.in");
  }
};

}  // namespace

TEST(DerivedProperties, AreComputedBeforeAnythingRunsAndReachDownstreamLinksInTheSameEvaluation) {
  Net n;
  n.net.addLink({{"doubler", "twice"}, {"down", "offset"}, false});
  auto& doubler = static_cast<Doubler&>(*n.net.find("doubler"));
  doubler.factor.set(3);
  EvaluationContext ctx;
  Evaluator(n.net).evaluate(ctx);
  EXPECT_EQ(doubler.twice.get(), 6.0f);
  EXPECT_DOUBLE_EQ(static_cast<NumberSink*>(n.net.find("sink"))->last, 1 + 6);  // one evaluation, no lag
}

TEST(DerivedProperties, AreOnlySourcesOfLinksAndNeverWriteUpstream) {
  Net n;
  auto why = [&](const PropertyLink& l) -> std::string {
    try {
      n.net.addLink(l);
    } catch (const NetworkError& e) {
      return e.what();
    }
    return {};
  };
  n.net.add(std::make_unique<AddNumbers>(), "other");  // float offsets to link with
  EXPECT_NE(why({{"other", "offset"}, {"doubler", "twice"}, false}).find("derived"), std::string::npos);
  EXPECT_NE(why({{"doubler", "twice"}, {"other", "offset"}, true}).find("derived"), std::string::npos);
  n.net.add(std::make_unique<AddNumbers>(), "before");
  n.net.connect("before.sum", "doubler.in");  // replaces up.value: `before` is upstream now
  n.net.connect("up.value", "before.a");
  EXPECT_NE(why({{"doubler", "twice"}, {"before", "offset"}, false}).find("upstream"), std::string::npos);
  EXPECT_EQ(why({{"doubler", "twice"}, {"other", "offset"}, false}), "");
  // A connection that would put the link's target upstream is refused too.
  auto reason = n.net.whyNotConnectable(*n.net.find("aside")->outport("value"), *n.net.find("other")->inport("a"));
  EXPECT_FALSE(reason.has_value());  // aside -> other: other is still not upstream of the doubler
  n.net.connect("aside.value", "other.a");
  reason = n.net.whyNotConnectable(*n.net.find("other")->outport("sum"), *n.net.find("before")->inport("b"));
  ASSERT_TRUE(reason.has_value());
  EXPECT_NE(reason->find("derived"), std::string::npos) << *reason;
}

TEST(DerivedProperties, AreNeverSavedAndASavedValueIsIgnored) {
  Net n;
  static_cast<Doubler&>(*n.net.find("doubler")).factor.set(5);
  EvaluationContext ctx;
  Evaluator(n.net).evaluate(ctx);
  const auto j = nlohmann::json::parse(workspaceToText(n.net, n.registry));
  EXPECT_EQ(j["processors"][1]["properties"], (nlohmann::json{{"factor", 5}}));
  auto again = workspaceFromText(R"({"format": "voxflow-workspace", "version": 2,
      "processors": [{"id": "d", "type": "TestDoubler", "properties": {"twice": 40}}]})", n.registry);
  EXPECT_TRUE(again.ok());
  EXPECT_EQ(static_cast<Doubler*>(again.network->find("d"))->twice.get(), 2);
}

TEST(Time, SelectorsAndSourcesOfferTheirStepUnlessTheWorkspaceNamesTheTime) {
  Network net;
  net.add(std::make_unique<VolumeSource>(), "source");
  net.add(std::make_unique<TimeStepSelector>(), "select_0");
  net.add(std::make_unique<TimeStepSelector>(), "select_1");
  net.add(std::make_unique<NumberSource>(), "other");
  auto paths = [&] {
    std::vector<std::string> out;
    for (Property* p : net.timeProperties()) out.push_back(p->owner()->id() + "." + p->id());
    return out;
  };
  // The selectors pick the steps: the source's own step is not the time.
  EXPECT_EQ(paths(), (std::vector<std::string>{"select_0.current", "select_1.current"}));
  net.setTime(3);
  EXPECT_EQ(net.find("select_1")->property("current")->toJson(), 3);
  EXPECT_EQ(net.find("source")->property("timestep")->toJson(), 0);
  Network alone;
  alone.add(std::make_unique<VolumeSource>(), "source");
  ASSERT_EQ(alone.timeProperties().size(), 1u);  // without selectors, it is
  EXPECT_EQ(alone.timeProperties()[0]->id(), "timestep");
  net.setTimeTargets({{"select_0", "current"}});
  EXPECT_EQ(paths(), std::vector<std::string>{"select_0.current"});
  net.setTime(1);
  EXPECT_EQ(net.find("select_0")->property("current")->toJson(), 1);
  EXPECT_EQ(net.find("select_1")->property("current")->toJson(), 3);
  Network empty;
  EXPECT_THROW(empty.setTime(0), NetworkError);
}

TEST(Time, AWorkspaceSavesWhatDrivesItsTimeAndRefusesWhatCannot) {
  ProcessorRegistry registry;
  registerTestProcessors(registry);
  registry.add<TimeStepSelector>();
  auto w = workspaceFromText(R"({"format": "voxflow-workspace", "version": 2,
      "processors": [{"id": "a", "type": "TimeStepSelector"}, {"id": "b", "type": "TimeStepSelector"}],
      "time": "b.current"})", registry);
  ASSERT_TRUE(w.ok()) << w.problems.front().toString();
  ASSERT_EQ(w.network->timeTargets(), (std::vector<PropertyPath>{{"b", "current"}}));
  const auto j = nlohmann::json::parse(workspaceToText(*w.network, registry));
  EXPECT_EQ(j["time"], "b.current");
  auto bad = workspaceFromText(R"({"format": "voxflow-workspace", "version": 2,
      "processors": [{"id": "a", "type": "TimeStepSelector"}, {"id": "n", "type": "NumberSink"}],
      "time": ["a.nothing", "n.label", 7]})", registry);
  ASSERT_EQ(bad.problems.size(), 3u);
  EXPECT_NE(bad.problems[0].toString().find("/time/0"), std::string::npos);
  EXPECT_NE(bad.problems[1].what.find("string property"), std::string::npos) << bad.problems[1].what;
  EXPECT_NE(bad.problems[2].what.find("\"processor.property\""), std::string::npos);
}
