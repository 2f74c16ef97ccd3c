// Connecting many processors: Network::connectAll makes exactly the
// connections that connect() one after another would, with one cycle check
// for all of them, so a 50,000-processor chain loads in any order (issue 14,
// class 4). Tests never assert on time; the robustness catalogue bounds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "test_processors.h"
#include "voxflow/graph/network.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;
using namespace voxflow::test;

namespace {

constexpr int kChain = 50'000;

// NumberSource -> AddNumbers -> ... -> AddNumbers -> NumberSink, with the
// connections in the given order of the chain's links.
std::string chainWorkspace(int n, const std::vector<int>& linkOrder, bool closeCycle = false) {
  std::string text = R"({"format": "voxflow-workspace", "version": 1, "processors": [)";
  text += R"({"id": "src", "type": "NumberSource"}, {"id": "sink", "type": "NumberSink"})";
  for (int i = 0; i < n; ++i) text += R"(, {"id": "a)" + std::to_string(i) + R"(", "type": "AddNumbers"})";
  text += R"(], "connections": [)";
  bool first = true;
  auto add = [&](const std::string& from, const std::string& to) {
    text += (first ? "" : ", ") + std::string("[\"") + from + "\", \"" + to + "\"]";
    first = false;
  };
  for (int link : linkOrder) {
    // Link k joins stage k-1 to stage k; stage -1 is the source, n the sink.
    const std::string from = link == 0 ? "src.value" : "a" + std::to_string(link - 1) + ".sum";
    const std::string to = link == n ? "sink.in" : "a" + std::to_string(link) + ".a";
    add(from, to);
  }
  if (closeCycle) add("a" + std::to_string(n - 1) + ".sum", "a0.b");
  text += "]}";
  return text;
}

std::vector<int> links(int n) {
  std::vector<int> order(n + 1);
  for (int i = 0; i <= n; ++i) order[i] = i;
  return order;
}

ProcessorRegistry registry() {
  ProcessorRegistry r;
  registerTestProcessors(r);
  return r;
}

void expectWholeChain(const LoadedWorkspace& w, int n) {
  EXPECT_TRUE(w.ok()) << (w.problems.empty() ? "" : w.problems.front().toString());
  EXPECT_EQ(w.network->processors().size(), static_cast<std::size_t>(n + 2));
  EXPECT_EQ(w.network->connections().size(), static_cast<std::size_t>(n + 1));
  EXPECT_TRUE(w.network->isDownstream(*w.network->find("src"), *w.network->find("sink")));
}

}  // namespace

TEST(NetworkScale, AChainLoadsForwards) {
  auto r = registry();
  expectWholeChain(workspaceFromText(chainWorkspace(kChain, links(kChain)), r), kChain);
}

TEST(NetworkScale, AChainLoadsBackwards) {
  auto r = registry();
  auto order = links(kChain);
  std::reverse(order.begin(), order.end());
  expectWholeChain(workspaceFromText(chainWorkspace(kChain, order), r), kChain);
}

TEST(NetworkScale, AChainLoadsShuffled) {
  auto r = registry();
  auto order = links(kChain);
  std::shuffle(order.begin(), order.end(), std::mt19937(14));
  expectWholeChain(workspaceFromText(chainWorkspace(kChain, order), r), kChain);
}

TEST(NetworkScale, TheConnectionThatClosesACycleIsRefusedAndNamed) {
  auto r = registry();
  auto order = links(kChain);
  std::reverse(order.begin(), order.end());
  auto w = workspaceFromText(chainWorkspace(kChain, order, /*closeCycle=*/true), r);
  ASSERT_EQ(w.problems.size(), 1u);
  const auto text = w.problems[0].toString();
  EXPECT_NE(text.find("/connections/" + std::to_string(kChain + 1)), std::string::npos) << text;
  EXPECT_NE(text.find("it would close a cycle"), std::string::npos) << text;
  EXPECT_EQ(w.network->connections().size(), static_cast<std::size_t>(kChain + 1));
}

// On random small graphs, connectAll refuses and makes exactly what
// connect() one at a time does, messages included. (Each inport is asked
// for at most once: where connect() replaces, connectAll refuses.)
TEST(NetworkScale, ConnectAllAgreesWithConnectingOneByOne) {
  std::mt19937 random(1);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 2 + static_cast<int>(random() % 7);
    Network one, all;
    for (Network* net : {&one, &all})
      for (int i = 0; i < n; ++i) net->add(std::make_unique<AddNumbers>(), "p" + std::to_string(i));
    std::vector<std::string> inports;
    for (int i = 0; i < n; ++i)
      for (const char* port : {".a", ".b"}) inports.push_back("p" + std::to_string(i) + port);
    std::shuffle(inports.begin(), inports.end(), random);
    inports.resize(random() % inports.size());
    std::vector<std::pair<std::string, std::string>> requests;
    for (const auto& to : inports) requests.emplace_back("p" + std::to_string(random() % n) + ".sum", to);
    std::vector<std::optional<std::string>> expected;
    for (const auto& [from, to] : requests) {
      try {
        one.connect(from, to);
        expected.emplace_back();
      } catch (const NetworkError& e) {
        expected.emplace_back(e.what());
      }
    }
    std::vector<Connection> batch;
    for (const auto& [from, to] : requests) batch.push_back({all.findOutport(from), all.findInport(to)});
    EXPECT_EQ(all.connectAll(batch), expected) << "trial " << trial;
    auto paths = [](const Network& net) {
      std::vector<std::string> out;
      for (const auto& c : net.connections()) out.push_back(c.from->path() + ">" + c.to->path());
      std::sort(out.begin(), out.end());
      return out;
    };
    EXPECT_EQ(paths(all), paths(one)) << "trial " << trial;
  }
}

TEST(NetworkScale, ConnectAllRefusesATakenSingleInport) {
  Network net;
  for (const char* id : {"x", "y", "z"}) net.add(std::make_unique<AddNumbers>(), id);
  std::vector<Connection> batch{{net.findOutport("x.sum"), net.findInport("z.a")},
                                {net.findOutport("y.sum"), net.findInport("z.a")}};
  const auto result = net.connectAll(batch);
  EXPECT_FALSE(result[0]);
  ASSERT_TRUE(result[1]);
  EXPECT_EQ(*result[1], "inport z.a takes one connection and already has x.sum");
  EXPECT_TRUE(net.isConnected(*net.findOutport("x.sum"), *net.findInport("z.a")));
}

TEST(NetworkScale, FindByIdFollowsAddAndRemove) {
  Network net;
  net.add(std::make_unique<AddNumbers>(), "a");
  net.add(std::make_unique<AddNumbers>(), "b");
  EXPECT_NE(net.find("a"), nullptr);
  auto removed = net.remove("a");
  EXPECT_EQ(net.find("a"), nullptr);
  EXPECT_EQ(net.find("b")->id(), "b");
  net.add(std::move(removed), "a");
  EXPECT_EQ(net.find("a")->id(), "a");
  EXPECT_EQ(net.uniqueId("AddNumbers"), "addnumbers");
}
