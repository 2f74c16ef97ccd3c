#include <gtest/gtest.h>

#include <algorithm>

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

// ---------------------------------------------------------------------------
// Links whose source is a property a composite exposes. The exposed
// property is an inner processor's; a change made to it (by a typed set as
// the editor's slider and Play do, by fromJson as workspaces, Python and
// animation tracks do, by text as `voxflow render --set` does, or through
// the network's time) must follow the links of every network that sees it.
// MotionEdges.current -> MotionLegend.current once did not, and a still of
// step 5 was labelled "t = 3".

#include "voxflow/properties/color_property.h"
#include "voxflow/composite/composite.h"
#include "voxflow/properties/transfer_function_property.h"

namespace {

// One property of every kind a link can join.
class AllKinds : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"AllKinds", "All Kinds", "Test", "One property of every kind."};
  AllKinds() : Processor(processorInfo) {
    step.setTimeOffer(Property::TimeOffer::Yes);
    for (Property* p : all()) addProperty(*p);
  }
  std::vector<Property*> all() {
    return {&flag, &step, &amount, &size, &cells, &point, &position, &plane, &colour,
            &mode, &label, &file, &camera, &tf};
  }
  // The k-th set of values (k >= 1), each different from the defaults and
  // from the other sets, made by typed set() calls.
  void setVariant(int k) {
    flag.set(k % 2 == 1);
    step.set(k);
    amount.set(0.25f * static_cast<float>(k));
    size.set({k, 2 * k});
    cells.set({k, k + 1, k + 2});
    point.set({0.5f * k, -0.5f * k});
    position.set({k, 0, -k});
    plane.set({0, 0, 1, static_cast<float>(k)});
    colour.set({0.1f * k, 0.2f, 0.3f, 1.0f});
    mode.set(k % 2 == 1 ? "b" : "c");
    label.set("label " + std::to_string(k));
    file.set(std::filesystem::path("/data") / ("file" + std::to_string(k) + ".nii"));
    Camera c;
    c.eye = {0.0f, static_cast<float>(k), 300.0f};
    camera.set(c);
    tf.set(TransferFunction({{0.0f, {0, 0, 0, 0}}, {0.1f * k, {1, 0.5f, 0.2f, 1}}, {1.0f, {1, 1, 1, 1}}}));
  }
  BoolProperty flag{"flag", "Flag", false};
  IntProperty step{"step", "Step", 0, 0, 100};
  FloatProperty amount{"amount", "Amount", 0.0f, -10.0f, 10.0f};
  IVec2Property size{"size", "Size", {0, 0}, {0, 0}, {100, 100}};
  IVec3Property cells{"cells", "Cells", {0, 0, 0}, {0, 0, 0}, {100, 100, 100}};
  Vec2Property point{"point", "Point", {0, 0}, {-10, -10}, {10, 10}};
  Vec3Property position{"position", "Position", {0, 0, 0}, {-10, -10, -10}, {10, 10, 10}};
  Vec4Property plane{"plane", "Plane", {0, 0, 1, 0}, {-10, -10, -10, -10}, {10, 10, 10, 10}};
  ColorProperty colour{"colour", "Colour", glm::vec4(0.0f)};
  OptionProperty mode{"mode", "Mode", {{"a", "A"}, {"b", "B"}, {"c", "C"}}, "a"};
  StringProperty label{"label", "Label", ""};
  FilePathProperty file{"file", "File"};
  CameraProperty camera{"camera", "Camera"};
  TransferFunctionProperty tf{"tf", "Transfer function", TransferFunction::preset("grayscale")};

 protected:
  void process(EvaluationContext&) override {}
};

// top:  box (Composite) { group (Composite) { all (AllKinds) } }   mirror (AllKinds)
// Every property of `all` is exposed by group and again by box; the top
// network links box.<id> -> mirror.<id>.
struct Nested {
  Network top;
  AllKinds* all = nullptr;
  AllKinds& mirror = static_cast<AllKinds&>(top.add(std::make_unique<AllKinds>(), "mirror"));
  AllKinds donor;  // outside any network: the values to set
  Composite* group = nullptr;
  Composite* box = nullptr;
  Nested() {
    auto boxOwned = std::make_unique<Composite>();
    auto groupOwned = std::make_unique<Composite>();
    all = static_cast<AllKinds*>(&groupOwned->inner().add(std::make_unique<AllKinds>(), "all"));
    for (Property* p : all->all()) groupOwned->exposeInnerProperty("all." + p->id());
    group = groupOwned.get();
    boxOwned->inner().add(std::move(groupOwned), "group");
    for (Property* p : all->all()) boxOwned->exposeInnerProperty("group." + p->id());
    box = boxOwned.get();
    top.add(std::move(boxOwned), "box");
    for (Property* p : all->all()) top.addLink({{"box", p->id()}, {"mirror", p->id()}, false});
  }
  void expectMirrorFollows(const std::string& how) {
    for (Property* p : all->all())
      EXPECT_EQ(mirror.property(p->id())->toJson(), p->toJson()) << p->typeName() << " " << p->id() << " set " << how;
  }
};

}  // namespace

TEST(LinksThroughComposites, ExposedPropertiesAreTheInnerObjectsAtEveryLevel) {
  Nested n;
  for (Property* p : n.all->all()) {
    EXPECT_EQ(n.top.findProperty("box." + p->id()), p);
    EXPECT_EQ(n.box->inner().findProperty("group." + p->id()), p);
  }
}

TEST(LinksThroughComposites, EveryKindFollowsATypedSetInside) {
  Nested n;
  n.all->setVariant(1);  // what the slider, Play and C++ code do
  n.expectMirrorFollows("by a typed set on the inner processor");
  EXPECT_EQ(n.mirror.step.get(), 1);
  EXPECT_EQ(n.mirror.label.get(), "label 1");
}

TEST(LinksThroughComposites, EveryKindFollowsFromJsonThroughTheOuterPath) {
  Nested n;
  n.donor.setVariant(2);
  for (Property* p : n.all->all()) {
    Property* outer = n.top.findProperty("box." + p->id());  // as a workspace, Python or a track reaches it
    ASSERT_FALSE(outer->fromJson(n.donor.property(p->id())->toJson())) << p->id();
  }
  n.expectMirrorFollows("by fromJson");
  EXPECT_EQ(n.mirror.step.get(), 2);
}

TEST(LinksThroughComposites, EveryKindFollowsTextAsInTheCommandLinesSet) {
  Nested n;
  n.donor.setVariant(3);
  for (Property* p : n.all->all()) {
    Property* outer = n.top.findProperty("box." + p->id());
    const auto j = n.donor.property(p->id())->toJson();
    const std::string text = j.is_string() ? j.get<std::string>() : j.dump();  // --set box.label=label 3
    ASSERT_FALSE(outer->setFromString(text)) << p->id() << " = " << text;
  }
  n.expectMirrorFollows("by setFromString");
  EXPECT_EQ(n.mirror.step.get(), 3);
}

TEST(LinksThroughComposites, TheNetworksTimeReachesALinkedProperty) {
  Nested n;
  // The int offers itself as time; at the top it is seen through box, and
  // mirror offers itself too: both are set, and the link agrees.
  n.top.setTime(7);
  EXPECT_EQ(n.all->step.get(), 7);
  EXPECT_EQ(n.mirror.step.get(), 7);
  n.top.setTimeTargets({{"box", "step"}});
  n.top.setTime(9);
  EXPECT_EQ(n.all->step.get(), 9);
  EXPECT_EQ(n.mirror.step.get(), 9);
}

TEST(LinksThroughComposites, LinksInsideStillWorkAndInwardLinksToo) {
  Nested n;
  // An inner link inside group (all.step -> twin.step) and an inward link at
  // the top (mirror -> box, the other way) both follow, without loops.
  auto& twin = static_cast<AllKinds&>(n.group->inner().add(std::make_unique<AllKinds>(), "twin"));
  n.group->inner().addLink({{"all", "step"}, {"twin", "step"}, false});
  n.top.removeLink({{"box", "label"}, {"mirror", "label"}, false});
  n.top.addLink({{"mirror", "label"}, {"box", "label"}, true});
  n.all->step.set(11);
  EXPECT_EQ(twin.step.get(), 11);
  EXPECT_EQ(n.mirror.step.get(), 11);
  n.mirror.label.set("from outside");
  EXPECT_EQ(n.all->label.get(), "from outside");
  n.all->label.set("from inside");
  EXPECT_EQ(n.mirror.label.get(), "from inside");
}

TEST(LinksThroughComposites, AnUnexposedInnerPropertyStaysInside) {
  // Only an exposed property is the composite's; one that is not exposed
  // must not reach outer links that happen to use the same id.
  Network top;
  auto& mirror = static_cast<AllKinds&>(top.add(std::make_unique<AllKinds>(), "mirror"));
  auto owned = std::make_unique<Composite>();
  auto& inside = static_cast<AllKinds&>(owned->inner().add(std::make_unique<AllKinds>(), "all"));
  auto& other = static_cast<AllKinds&>(owned->inner().add(std::make_unique<AllKinds>(), "other"));
  owned->exposeInnerProperty("all.step");
  top.add(std::move(owned), "box");
  top.addLink({{"box", "step"}, {"mirror", "step"}, false});
  other.step.set(5);  // same id, not exposed
  EXPECT_EQ(mirror.step.get(), 0);
  inside.step.set(6);
  EXPECT_EQ(mirror.step.get(), 6);
}

// A long chain of both-way links: one change reaches every property, from
// either end, as one wave (linear memory and stack; the robustness catalogue
// bounds the memory of the same chain through the CLI).
TEST(Links, ALongBothWayChainCarriesAChangeFromEitherEnd) {
  constexpr int n = 8000;
  Network net;
  std::vector<NumberSource*> chain;
  for (int i = 0; i < n; ++i)
    chain.push_back(&static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "n" + std::to_string(i))));
  for (int i = 0; i + 1 < n; ++i)
    net.addLink({{"n" + std::to_string(i), "value"}, {"n" + std::to_string(i + 1), "value"}, true});
  chain.front()->value.set(42);
  EXPECT_TRUE(std::all_of(chain.begin(), chain.end(), [](auto* p) { return p->value.get() == 42; }));
  chain.back()->value.set(-17);
  EXPECT_TRUE(std::all_of(chain.begin(), chain.end(), [](auto* p) { return p->value.get() == -17; }));
  chain[n / 2]->value.set(5);
  EXPECT_TRUE(std::all_of(chain.begin(), chain.end(), [](auto* p) { return p->value.get() == 5; }));
}

// Removing a link keeps the rest working (the index of links is rebuilt).
TEST(Links, RemovingALinkLeavesTheOthersFollowing) {
  Three t;
  t.net.addLink({{"a", "value"}, {"b", "value"}, true});
  t.net.addLink({{"b", "value"}, {"c", "value"}, false});
  t.net.removeLink({{"a", "value"}, {"b", "value"}, true});
  t.a.value.set(8);
  EXPECT_NE(t.b.value.get(), 8);
  t.b.value.set(6);
  EXPECT_EQ(t.c.value.get(), 6);
  EXPECT_NE(t.a.value.get(), 6);
  t.net.remove("c");
  t.b.value.set(4);  // no link left: nothing to follow, nothing dangling
  EXPECT_EQ(t.b.value.get(), 4);
}
