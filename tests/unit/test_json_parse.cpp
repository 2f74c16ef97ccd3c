// Deeply nested JSON is refused at parse time with a place, never parsed
// into a document whose copy or destruction overflows the stack (issue 14,
// class 2).
#include <gtest/gtest.h>

#include "test_processors.h"
#include "voxflow/io/json_parse.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;
using json = nlohmann::json;

namespace {

std::string nested(std::size_t levels, char open, char close, const std::string& inner = "1") {
  return std::string(levels, open) + inner + std::string(levels, close);
}

}  // namespace

TEST(JsonParse, NestingUpToTheLimitParses) {
  const auto text = nested(kMaxJsonDepth, '[', ']');
  const json j = parseJson(text);
  const json* p = &j;
  std::size_t depth = 0;
  while (p->is_array()) {
    p = &(*p)[0];
    ++depth;
  }
  EXPECT_EQ(depth, kMaxJsonDepth);
  EXPECT_EQ(*p, 1);
}

TEST(JsonParse, DeeperNestingIsAParseErrorAtTheByteThatPassesTheLimit) {
  const auto text = nested(1'000'000, '[', ']');
  try {
    parseJson(text);
    FAIL() << "a million nested arrays parsed";
  } catch (const json::parse_error& e) {
    EXPECT_EQ(e.byte, kMaxJsonDepth + 1) << "1-based, like nlohmann's own errors";
    EXPECT_NE(std::string(e.what()).find("nest deeper than 512"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(parseJsonOrDiscarded(text).is_discarded());
}

TEST(JsonParse, BracketsInsideStringsDoNotCount) {
  const std::string text = R"({"a": ")" + std::string(2000, '[') + R"(\"[[[", "b": [1]})";
  EXPECT_EQ(findExcessNesting(text, 2), std::string_view::npos);
  const json j = parseJson(text, 2);
  EXPECT_EQ(j["b"][0], 1);
  EXPECT_EQ(findExcessNesting(R"({"a": {"b": {}}})", 2), 12u);
}

TEST(JsonParse, MalformedTextIsStillAnOrdinaryParseError) {
  EXPECT_THROW(parseJson("{\"a\": }"), json::parse_error);
  EXPECT_TRUE(parseJsonOrDiscarded("{\"a\": }").is_discarded());
}

TEST(JsonParse, AWorkspaceWithADeepEditorObjectIsAProblemNotACrash) {
  ProcessorRegistry registry;
  test::registerTestProcessors(registry);
  // The issue's 0.6 MB workspace: "editor" nests 100,000 objects.
  std::string deep;
  for (int i = 0; i < 100'000; ++i) deep += "{\"a\":";
  deep += "1" + std::string(100'000, '}');
  const std::string text = R"({"format": "voxflow-workspace", "version": 1, "processors": [
    {"id": "src", "type": "NumberSource", "editor": )" + deep + "}]}";
  auto w = workspaceFromText(text, registry);
  ASSERT_EQ(w.problems.size(), 1u);
  EXPECT_NE(w.problems[0].toString().find("line 2"), std::string::npos) << w.problems[0].toString();
  EXPECT_NE(w.problems[0].toString().find("nest deeper than"), std::string::npos) << w.problems[0].toString();
}

TEST(JsonParse, SetFromStringIsBoundedToo) {
  StringProperty s{"s", "S", "x"};
  // Too deep for JSON, so it is taken as the plain string it also is.
  const auto text = nested(100'000, '[', ']');
  EXPECT_FALSE(s.setFromString(text));
  EXPECT_EQ(s.get(), text);
}
