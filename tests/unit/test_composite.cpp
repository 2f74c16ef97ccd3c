// Composite processors: grouping processors into one node gives the same
// result, its exposed property IS the inner one, only what changed runs
// inside, a workspace saves it as a nested network, ungrouping restores the
// flat network, and a composite file makes a processor type without C++.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "test_processors.h"
#include "voxflow/composite/composite.h"
#include "voxflow/composite/composite_file.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/composite/grouping.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;
using namespace voxflow::test;

namespace {

//   a --> add1 --> add2 --> sink       (a linked to b: b.value follows a.value)
//   b ----^
struct Chain {
  ProcessorRegistry registry;
  std::unique_ptr<Network> net = std::make_unique<Network>();
  EvaluationContext ctx;
  Chain() {
    registerTestProcessors(registry);
    registry.add<Composite>();
    auto& a = static_cast<NumberSource&>(net->add(std::make_unique<NumberSource>(), "a"));
    net->add(std::make_unique<NumberSource>(), "b");
    auto& add1 = static_cast<AddNumbers&>(net->add(std::make_unique<AddNumbers>(), "add1"));
    auto& add2 = static_cast<AddNumbers&>(net->add(std::make_unique<AddNumbers>(), "add2"));
    net->add(std::make_unique<NumberSink>(), "sink");
    net->connect("a.value", "add1.a");
    net->connect("b.value", "add1.b");
    net->connect("add1.sum", "add2.a");
    net->connect("add2.sum", "sink.in");
    a.value.set(2);
    add1.offset.set(1.5f);
    add2.offset.set(-0.25f);
  }
  double evaluate() {
    Evaluator(*net).evaluate(ctx);
    return static_cast<NumberSink*>(net->find("sink"))->last;
  }
};

}  // namespace

TEST(Composite, GroupingGivesTheSameResultAndExposesWhatCrossesTheBorder) {
  Chain c;
  const double flat = c.evaluate();
  EXPECT_DOUBLE_EQ(flat, 2 + 1 + 1.5 - 0.25);
  auto& knob = static_cast<AddNumbers&>(c.net->add(std::make_unique<AddNumbers>(), "knob"));  // a float to link
  c.net->addLink({{"knob", "offset"}, {"add2", "offset"}, false});  // a link into the group
  Composite& group = groupIntoComposite(*c.net, {"add1", "add2"}, "adder");
  EXPECT_EQ(c.net->find("add1"), nullptr);
  EXPECT_NE(group.inner().find("add1"), nullptr);
  // One inport per outside outport, one outport per inner outport used outside.
  ASSERT_EQ(group.inports().size(), 2u);
  EXPECT_EQ(group.inports()[0]->name(), "a");
  EXPECT_EQ(group.inports()[1]->name(), "b");
  ASSERT_EQ(group.outports().size(), 1u);
  EXPECT_TRUE(c.net->isConnected(*c.net->findOutport("adder.sum"), *c.net->findInport("sink.in")));
  // The linked property is exposed: the very inner object, under its id.
  Property* offset = group.property("offset");
  ASSERT_NE(offset, nullptr);
  EXPECT_EQ(offset, group.inner().findProperty("add2.offset"));
  EXPECT_EQ(c.net->links().back().to, (PropertyPath{"adder", "offset"}));
  knob.offset.set(3.0f);  // through the link: add2.offset = 3
  EXPECT_DOUBLE_EQ(c.evaluate(), 2 + 1 + 1.5 + 3);
}

TEST(Composite, OnlyWhatChangedRunsInside) {
  Chain c;
  Composite& group = groupIntoComposite(*c.net, {"add1", "add2"}, "adder");
  c.evaluate();
  Processor& add1 = *group.inner().find("add1");
  Processor& add2 = *group.inner().find("add2");
  ASSERT_EQ(add1.stats().runCount, 1u);
  group.inner().findProperty("add2.offset")->fromJson(2.0);
  EXPECT_FALSE(group.isValid());  // an inner change invalidates the composite
  EXPECT_DOUBLE_EQ(c.evaluate(), 2 + 1 + 1.5 + 2);
  EXPECT_EQ(add1.stats().runCount, 1u);
  EXPECT_EQ(add2.stats().runCount, 2u);
  // An outside change reaches inside through the exposed inport.
  static_cast<NumberSource*>(c.net->find("b"))->value.set(10);
  EXPECT_DOUBLE_EQ(c.evaluate(), 2 + 10 + 1.5 + 2);
  EXPECT_EQ(add1.stats().runCount, 2u);
  // Nothing changed: nothing runs, outside or in.
  const auto runs = group.stats().runCount;
  c.evaluate();
  EXPECT_EQ(group.stats().runCount, runs);
}

TEST(Composite, AWorkspaceSavesItAsANestedNetworkAndLoadsItBack) {
  Chain c;
  Composite& group = groupIntoComposite(*c.net, {"add1", "add2"}, "adder");
  group.exposeInnerProperty("add1.offset");  // saved once, at the composite's level
  const double before = c.evaluate();
  const std::string text = workspaceToText(*c.net, c.registry);
  const auto j = nlohmann::json::parse(text);
  const auto& entry = j["processors"][3];
  ASSERT_EQ(entry["type"], "Composite");
  EXPECT_EQ(entry["properties"]["offset"], 1.5);
  const auto& inside = entry["composite"]["network"]["processors"];
  ASSERT_EQ(inside.size(), 2u);
  EXPECT_FALSE(inside[0].contains("properties"));          // add1.offset is exposed: not saved twice
  EXPECT_EQ(inside[1]["properties"]["offset"], -0.25);      // add2.offset is not
  EXPECT_EQ(entry["composite"]["inports"][0], (nlohmann::json{{"name", "a"}, {"to", {"add1.a"}}}));

  auto loaded = workspaceFromText(text, c.registry);
  ASSERT_TRUE(loaded.ok()) << loaded.problems.front().toString();
  EXPECT_EQ(workspaceToText(*loaded.network, c.registry), text);
  c.net = std::move(loaded.network);
  EXPECT_DOUBLE_EQ(c.evaluate(), before);
}

TEST(Composite, UngroupingRestoresTheFlatNetwork) {
  Chain c;
  const std::string flat = workspaceToText(*c.net, c.registry);
  groupIntoComposite(*c.net, {"add1", "add2"}, "adder");
  const auto ids = ungroupComposite(*c.net, "adder");
  EXPECT_EQ(ids, (std::vector<std::string>{"add1", "add2"}));
  EXPECT_EQ(c.net->find("adder"), nullptr);
  // The same processors and connections (the two come back at the end).
  auto again = nlohmann::json::parse(workspaceToText(*c.net, c.registry));
  auto original = nlohmann::json::parse(flat);
  EXPECT_EQ(again["processors"].size(), original["processors"].size());
  auto sorted = [](nlohmann::json list) {
    std::sort(list.begin(), list.end());
    return list;
  };
  EXPECT_EQ(sorted(again["connections"]), sorted(original["connections"]));
  EXPECT_DOUBLE_EQ(c.evaluate(), 2 + 1 + 1.5 - 0.25);
  // A composite made in C++ does not come apart; an unknown id is refused.
  EXPECT_THROW(ungroupComposite(*c.net, "add1"), NetworkError);
  EXPECT_THROW(ungroupComposite(*c.net, "nobody"), NetworkError);
}

TEST(Composite, GroupingThatWouldMakeTheGroupFeedItselfIsRefusedAndChangesNothing) {
  Chain c;
  const std::string before = workspaceToText(*c.net, c.registry);
  // add1 -> add2 -> sink: grouping add1 with sink leaves add2 outside,
  // fed by the group and feeding it.
  EXPECT_THROW(groupIntoComposite(*c.net, {"add1", "sink"}), NetworkError);
  EXPECT_EQ(workspaceToText(*c.net, c.registry), before);
  EXPECT_THROW(groupIntoComposite(*c.net, {}), NetworkError);
  // The same id twice was removed twice (the second time: nothing, then used).
  try {
    groupIntoComposite(*c.net, {"add1", "add1"});
    FAIL() << "no error";
  } catch (const NetworkError& e) {
    EXPECT_NE(std::string(e.what()).find("'add1' is listed more than once"), std::string::npos) << e.what();
  }
  EXPECT_EQ(workspaceToText(*c.net, c.registry), before);
}

TEST(Composite, ACompositeFileIsAProcessorTypeMadeWithoutCxx) {
  Chain c;
  Composite& group = groupIntoComposite(*c.net, {"add1", "add2"}, "adder");
  group.exposeInnerProperty("add1.offset");
  const auto dir = std::filesystem::temp_directory_path() / ("voxflow-composite-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "TwoAdds.composite.json";
  saveCompositeFile(group, {"TwoAdds", "Two adds", "adds twice"}, c.registry, file);
  EXPECT_TRUE(isCompositeFile(file));
  registerCompositeFile(c.registry, file);
  ASSERT_NE(c.registry.find("TwoAdds"), nullptr);
  EXPECT_EQ(c.registry.find("TwoAdds")->info->description, "adds twice");
  // A second registration of the same type is refused with both names.
  EXPECT_THROW(registerCompositeFile(c.registry, file), std::runtime_error);

  // Use it in a fresh network: it starts with the values it was saved with.
  Network net;
  auto& src = static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "src"));
  auto made = c.registry.create("TwoAdds");
  ASSERT_NE(made, nullptr);
  net.add(std::move(made), "twice");
  auto& sink = static_cast<NumberSink&>(net.add(std::make_unique<NumberSink>(), "sink"));
  net.connect("src.value", "twice.a");
  net.connect("twice.sum", "sink.in");
  src.value.set(4);
  EvaluationContext ctx;
  Evaluator(net).evaluate(ctx);
  EXPECT_DOUBLE_EQ(sink.last, 4 + 1.5 - 0.25);
  // Saved by type, not with its inside.
  const auto j = nlohmann::json::parse(workspaceToText(net, c.registry));
  EXPECT_EQ(j["processors"][1]["type"], "TwoAdds");
  EXPECT_FALSE(j["processors"][1].contains("composite"));

  // A broken file says which file and what is wrong.
  std::ofstream(dir / "Broken.composite.json")
      << R"({"format": "voxflow-composite", "version": 1, "type": "Broken",
             "composite": {"network": {"processors": [{"id": "x", "type": "NoSuchType"}]},
                           "outports": [{"name": "out", "from": "x.value"}]}})";
  try {
    registerCompositeFile(c.registry, dir / "Broken.composite.json");
    FAIL() << "a broken composite file was registered";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Broken.composite.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("NoSuchType"), std::string::npos) << e.what();
  }
  EXPECT_EQ(c.registry.find("Broken"), nullptr);
  std::filesystem::remove_all(dir);
}

TEST(Composite, GroupingExposesTheMembersPropertiesTheFirstOfEachId) {
  Chain c;
  Composite& group = groupIntoComposite(*c.net, {"add1", "add2"}, "adder");
  // add1.offset is exposed; add2's offset has the same id and stays inside.
  ASSERT_NE(group.property("offset"), nullptr);
  EXPECT_EQ(group.property("offset")->owner()->id(), "add1");
  EXPECT_NO_THROW(group.exposeInnerProperty("add1.offset"));  // exposed already: nothing to do
  EXPECT_THROW(group.exposeInnerProperty("add2.offset"), NetworkError);
}
