#include <gtest/gtest.h>

#include "test_processors.h"
#include "voxflow/graph/network.h"

using namespace voxflow;
using namespace voxflow::test;

TEST(Network, AddsProcessorsWithUniqueIdsFromTheirType) {
  Network net;
  auto& a = net.add(std::make_unique<NumberSource>());
  auto& b = net.add(std::make_unique<NumberSource>());
  EXPECT_EQ(a.id(), "numbersource");
  EXPECT_EQ(b.id(), "numbersource2");
  EXPECT_EQ(net.find("numbersource2"), &b);
  EXPECT_THROW(net.add(std::make_unique<NumberSource>(), "numbersource"), NetworkError);
  EXPECT_THROW(net.add(std::make_unique<NumberSource>(), "has.dot"), NetworkError);
}

TEST(Network, RefusesATypeMismatchNamingBothEndsAndTypes) {
  Network net;
  auto& text = net.add(std::make_unique<TextSource>(), "words");
  auto& sink = net.add(std::make_unique<NumberSink>(), "sink");
  auto why = net.whyNotConnectable(*text.outport("text"), *sink.inport("in"));
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("words.text (Text)"), std::string::npos) << *why;
  EXPECT_NE(why->find("sink.in (Number)"), std::string::npos) << *why;
  try {
    net.connect("words.text", "sink.in");
    FAIL() << "expected NetworkError";
  } catch (const NetworkError& e) {
    EXPECT_EQ(std::string(e.what()), *why);
  }
  EXPECT_TRUE(net.connections().empty());
}

TEST(Network, RefusesACycle) {
  Network net;
  net.add(std::make_unique<NumberSource>(), "src");
  net.add(std::make_unique<AddNumbers>(), "a");
  net.add(std::make_unique<AddNumbers>(), "b");
  net.connect("src.value", "a.a");
  net.connect("a.sum", "b.a");
  try {
    net.connect("b.sum", "a.b");
    FAIL() << "expected NetworkError";
  } catch (const NetworkError& e) {
    EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("b.sum"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a.b"), std::string::npos) << e.what();
  }
  EXPECT_THROW(net.connect("a.sum", "a.b"), NetworkError);  // feeding itself
  EXPECT_EQ(net.connections().size(), 2u);
}

TEST(Network, SingleInportTakesOneConnectionMultiInportMany) {
  Network net;
  net.add(std::make_unique<NumberSource>(), "x");
  net.add(std::make_unique<NumberSource>(), "y");
  auto& add = net.add(std::make_unique<AddNumbers>(), "add");
  auto& sum = net.add(std::make_unique<SumAll>(), "sum");
  net.connect("x.value", "add.a");
  net.connect("y.value", "add.a");  // replaces x
  ASSERT_EQ(add.inport("a")->connections().size(), 1u);
  EXPECT_EQ(add.inport("a")->connections().front()->owner()->id(), "y");
  net.connect("x.value", "sum.in");
  net.connect("y.value", "sum.in");
  EXPECT_EQ(sum.inport("in")->connections().size(), 2u);
  EXPECT_THROW(net.connect("x.value", "sum.in"), NetworkError);  // already connected
}

TEST(Network, RemovingAProcessorDisconnectsAndUnlinksIt) {
  Network net;
  net.add(std::make_unique<NumberSource>(), "x");
  net.add(std::make_unique<NumberSource>(), "y");
  auto& add = net.add(std::make_unique<AddNumbers>(), "add");
  net.connect("x.value", "add.a");
  net.addLink({{"x", "value"}, {"y", "value"}, true});
  auto removed = net.remove("x");
  ASSERT_TRUE(removed);
  EXPECT_FALSE(add.inport("a")->isConnected());
  EXPECT_TRUE(removed->outport("value")->connections().empty());
  EXPECT_TRUE(net.links().empty());
  EXPECT_EQ(net.find("x"), nullptr);
  EXPECT_EQ(net.remove("nope"), nullptr);
}

TEST(Network, UnknownPortPathsAreNamed) {
  Network net;
  net.add(std::make_unique<NumberSource>(), "x");
  try {
    net.connect("x.nothing", "y.in");
    FAIL();
  } catch (const NetworkError& e) {
    EXPECT_NE(std::string(e.what()).find("x.nothing"), std::string::npos);
  }
}
