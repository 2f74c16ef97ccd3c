#include <gtest/gtest.h>

#include <fstream>

#include "test_processors.h"
#include "voxflow/workspace/missing_processor.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;
using namespace voxflow::test;
using json = nlohmann::json;

namespace {

ProcessorRegistry testRegistry() {
  ProcessorRegistry r;
  registerTestProcessors(r);
  return r;
}

std::filesystem::path tempDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("voxflow-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

const char* kGood = R"({
  "format": "voxflow-workspace", "version": 1,
  "processors": [
    {"id": "src", "type": "NumberSource", "properties": {"value": 5, "mode": "negated", "file": "data/a.nii"},
     "editor": {"x": 10, "y": 20}},
    {"id": "other", "type": "NumberSource"},
    {"id": "add", "type": "AddNumbers", "properties": {"offset": 0.5}},
    {"id": "sink", "type": "NumberSink"}
  ],
  "connections": [["src.value", "add.a"], ["other.value", "add.b"], ["add.sum", "sink.in"]],
  "links": [{"from": "src.value", "to": "other.value", "both": true}]
})";

std::vector<std::string> problemTexts(const LoadedWorkspace& w) {
  std::vector<std::string> out;
  for (auto& p : w.problems) out.push_back(p.toString());
  return out;
}

bool anyContains(const LoadedWorkspace& w, const std::string& a, const std::string& b = "") {
  for (auto& p : w.problems) {
    auto s = p.toString();
    if (s.find(a) != std::string::npos && s.find(b) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST(Workspace, LoadsProcessorsPropertiesConnectionsLinksAndEditorData) {
  auto registry = testRegistry();
  auto w = workspaceFromText(kGood, registry, {"/ws"});
  ASSERT_TRUE(w.ok()) << ::testing::PrintToString(problemTexts(w));
  auto& net = *w.network;
  ASSERT_EQ(net.processors().size(), 4u);
  auto* src = static_cast<NumberSource*>(net.find("src"));
  EXPECT_EQ(src->value.get(), 5);
  EXPECT_TRUE(src->mode.is("negated"));
  EXPECT_EQ(src->file.get(), std::filesystem::path("/ws/data/a.nii"));
  EXPECT_EQ(src->editorData()["x"], 10);
  EXPECT_EQ(net.connections().size(), 3u);
  ASSERT_EQ(net.links().size(), 1u);
  EXPECT_EQ(static_cast<NumberSource*>(net.find("other"))->value.get(), 5);  // linked
}

TEST(Workspace, TheEditorSectionIsKeptAsItIsAndMustBeAnObject) {
  auto registry = testRegistry();
  auto j = json::parse(kGood);
  j["editor"] = {{"layout", {{"properties", 480}, {"bottom", 200}}}};
  auto w = workspaceFromText(j.dump(), registry, {"/ws"});
  ASSERT_TRUE(w.ok()) << ::testing::PrintToString(problemTexts(w));
  EXPECT_EQ(w.network->editorData()["layout"]["properties"], 480);
  EXPECT_EQ(json::parse(workspaceToText(*w.network, registry, {"/ws"}))["editor"], j["editor"]);
  // Without editor data there is no section (older workspaces stay byte-identical).
  EXPECT_FALSE(json::parse(workspaceToText(*workspaceFromText(kGood, registry, {"/ws"}).network, registry, {"/ws"}))
                   .contains("editor"));
  j["editor"] = 3;
  EXPECT_TRUE(anyContains(workspaceFromText(j.dump(), registry, {"/ws"}), "/editor", "must be an object"));
}

TEST(Workspace, SaveLoadSaveGivesIdenticalJson) {
  auto registry = testRegistry();
  auto w = workspaceFromText(kGood, registry, {"/ws"});
  ASSERT_TRUE(w.ok());
  const std::string first = workspaceToText(*w.network, registry, {"/ws"});
  auto again = workspaceFromText(first, registry, {"/ws"});
  ASSERT_TRUE(again.ok()) << ::testing::PrintToString(problemTexts(again));
  EXPECT_EQ(workspaceToText(*again.network, registry, {"/ws"}), first);
  auto j = json::parse(first);
  EXPECT_EQ(j["processors"][0]["properties"]["file"], "data/a.nii");   // relative again
  EXPECT_FALSE(j["processors"][1].contains("properties") && j["processors"][1]["properties"].contains("mode"));
  EXPECT_EQ(j["connections"][0], json({"src.value", "add.a"}));
}

TEST(Workspace, ReportsEveryProblemAtOnceWithWhereItIs) {
  auto registry = testRegistry();
  const char* bad = R"({
    "format": "voxflow-workspace", "version": 1,
    "processors": [
      {"id": "src", "type": "NumberSource", "properties": {"value": "five", "mode": "loud", "colour": 1}},
      {"id": "big", "type": "NumberSource", "properties": {"value": 1000}},
      {"id": "ghost", "type": "VolumeWarper", "plugin": "warp"},
      {"id": "text", "type": "TextSource"},
      {"id": "a", "type": "AddNumbers"},
      {"id": "b", "type": "AddNumbers"},
      {"id": "sink", "type": "NumberSink"},
      {"id": "src", "type": "NumberSink"}
    ],
    "connections": [["text.text", "sink.in"], ["a.sum", "b.a"], ["b.sum", "a.a"],
                    ["src.nothing", "a.b"], ["nobody.value", "b.b"], "junk"],
    "links": [{"from": "src.value", "to": "text.none"}]
  })";
  auto w = workspaceFromText(bad, registry);
  EXPECT_FALSE(w.ok());
  const auto texts = problemTexts(w);
  EXPECT_TRUE(anyContains(w, "/processors/0/properties/value (processor 'src', property 'value')",
                          "expected a number, got a string"))
      << ::testing::PrintToString(texts);
  EXPECT_TRUE(anyContains(w, "/processors/0/properties/mode", "'loud' is not an option"));
  EXPECT_TRUE(anyContains(w, "/processors/0/properties/colour", "has no property 'colour'"));
  EXPECT_TRUE(anyContains(w, "/processors/1/properties/value", "1000 is outside the range -100 to 100"));
  EXPECT_TRUE(anyContains(w, "/processors/2/type", "unknown processor type 'VolumeWarper'"));
  EXPECT_TRUE(anyContains(w, "plugin 'warp'", "--plugin"));
  EXPECT_TRUE(anyContains(w, "/processors/7/id", "already exists"));
  EXPECT_TRUE(anyContains(w, "/connections/0", "the data types differ"));
  EXPECT_TRUE(anyContains(w, "/connections/2", "cycle"));
  EXPECT_TRUE(anyContains(w, "/connections/3/0", "has no outport 'nothing'"));
  EXPECT_TRUE(anyContains(w, "/connections/4/0", "no processor 'nobody'"));
  EXPECT_TRUE(anyContains(w, "/connections/5", "pair"));
  EXPECT_TRUE(anyContains(w, "/links/0", "text.none"));
  EXPECT_EQ(w.problems.size(), 12u) << ::testing::PrintToString(texts);
  // What could be built was built.
  EXPECT_NE(w.network->find("sink"), nullptr);
  // The unknown type is kept as a placeholder, so a save loses nothing.
  EXPECT_NE(dynamic_cast<MissingProcessor*>(w.network->find("ghost")), nullptr);
}

TEST(Workspace, SyntaxErrorsSayLineAndColumn) {
  auto registry = testRegistry();
  auto w = workspaceFromText("{\n  \"format\": \"voxflow-workspace\",\n  \"version\": 1,,\n}", registry);
  ASSERT_EQ(w.problems.size(), 1u);
  EXPECT_NE(w.problems[0].where.find("line 3"), std::string::npos) << w.problems[0].toString();
  EXPECT_NE(w.problems[0].what.find("invalid JSON"), std::string::npos);
}

TEST(Workspace, VersionsAreCheckedAndMigrated) {
  auto registry = testRegistry();
  auto newer = workspaceFromText(R"({"format": "voxflow-workspace", "version": 99})", registry);
  ASSERT_EQ(newer.problems.size(), 1u);
  EXPECT_NE(newer.problems[0].what.find("newer Voxflow"), std::string::npos);
  auto missing = workspaceFromText(R"({"format": "voxflow-workspace"})", registry);
  EXPECT_FALSE(missing.ok());
  auto wrongFormat = workspaceFromText(R"({"format": "inviwo", "version": 1})", registry);
  EXPECT_TRUE(anyContains(wrongFormat, "/format"));

  // The hook: a version-0 file whose connections were objects becomes version 1.
  std::vector<WorkspaceMigration> migrations{{0, [](json& ws) {
    json pairs = json::array();
    for (auto& c : ws["connections"]) pairs.push_back({c["out"], c["in"]});
    ws["connections"] = pairs;
  }}};
  for (const auto& m : workspaceMigrations()) migrations.push_back(m);  // and on to the current version
  json old = {{"version", 0}, {"connections", {{{"out", "a.x"}, {"in", "b.y"}}}}};
  std::vector<Problem> problems;
  migrateWorkspace(old, migrations, problems);
  EXPECT_TRUE(problems.empty());
  EXPECT_EQ(old["version"], kWorkspaceVersion);
  EXPECT_EQ(old["connections"][0], json({"a.x", "b.y"}));
}

TEST(Workspace, SavingIsAtomicAndKeepsTheOldFileOnFailure) {
  auto registry = testRegistry();
  auto dir = tempDir("save");
  auto w = workspaceFromText(kGood, registry, {dir});
  ASSERT_TRUE(w.ok());
  const auto file = dir / "pipeline.json";
  saveWorkspace(*w.network, registry, file);
  auto loaded = loadWorkspace(file, registry);
  ASSERT_TRUE(loaded.ok()) << ::testing::PrintToString(problemTexts(loaded));
  EXPECT_EQ(static_cast<NumberSource*>(loaded.network->find("src"))->file.get(), dir / "data/a.nii");

  // A failing save (target is a directory) leaves the folder as it was: no
  // temporary file behind, the previous workspace intact.
  std::ifstream in(file);
  std::string before((std::istreambuf_iterator<char>(in)), {});
  std::filesystem::create_directories(dir / "blocked.json" / "x");
  EXPECT_THROW(saveWorkspace(*w.network, registry, dir / "blocked.json"), std::runtime_error);
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++files;
  EXPECT_EQ(files, 2);  // pipeline.json and blocked.json/
  std::ifstream again(file);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(again)), {}), before);
  std::filesystem::remove_all(dir);
}

TEST(Workspace, AMissingFileIsAProblemNotACrash) {
  auto registry = testRegistry();
  auto w = loadWorkspace("/nonexistent/workspace.json", registry);
  ASSERT_EQ(w.problems.size(), 1u);
  EXPECT_NE(w.problems[0].toString().find("cannot open"), std::string::npos);
}
