// A workspace that names a processor type the registry does not know (its
// plugin is not loaded) keeps it as a placeholder: its properties, editor
// data, connections and links survive, a save writes the file back byte
// for byte, and loading the plugin later turns it into the real processor.
#include <gtest/gtest.h>

#include "base/canvas/canvas.h"
#include "standard_modules.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/workspace/missing_processor.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/plugin/processor_registry.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;

namespace {

// A workspace as Voxflow saves it, with the example plugin's ImageInvert
// between the renderer and the canvas, and a link into it.
std::string savedWithThePlugin() {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  registerStandardModules(loader, registryModules);
  loader.load(std::filesystem::path(VOXFLOW_PLUGIN_DIR) / "libvoxflow-example-plugin.so", registryModules);
  const char* text = R"({
    "format": "voxflow-workspace", "version": 2,
    "processors": [
      {"id": "source", "type": "VolumeSource", "properties": {"phantom": "vessels", "phantom_size": 32}},
      {"id": "slice", "type": "SliceRenderer", "properties": {"position": 0.4}},
      {"id": "invert", "type": "ImageInvert", "properties": {"amount": 0.75}, "editor": {"x": 200, "y": 40}},
      {"id": "canvas", "type": "Canvas", "properties": {"size": [32, 32]}}
    ],
    "connections": [["source.volume", "slice.volume"], ["slice.image", "invert.image"],
                    ["invert.image", "canvas.image"]],
    "links": [{"from": "slice.position", "to": "invert.amount"}]
  })";
  auto w = workspaceFromText(text, registry);
  EXPECT_TRUE(w.ok()) << w.problems.front().toString();
  return workspaceToText(*w.network, registry);
}

}  // namespace

TEST(MissingProcessor, IsKeptAsAPlaceholderAndSavedBackByteForByte) {
  const std::string original = savedWithThePlugin();
  ASSERT_NE(original.find("\"plugin\": \"example\""), std::string::npos) << original;

  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  registerStandardModules(loader, registryModules);
  auto w = workspaceFromText(original, registry);
  ASSERT_EQ(w.problems.size(), 1u);
  EXPECT_NE(w.problems[0].what.find("unknown processor type 'ImageInvert'"), std::string::npos);
  EXPECT_NE(w.problems[0].what.find("plugin 'example'"), std::string::npos);
  auto* placeholder = dynamic_cast<MissingProcessor*>(w.network->find("invert"));
  ASSERT_NE(placeholder, nullptr);
  EXPECT_EQ(placeholder->missingType(), "ImageInvert");
  EXPECT_NE(placeholder->status().toString().find("missing: ImageInvert, from plugin 'example'"), std::string::npos)
      << placeholder->status().toString();
  // Connected and linked through ports and properties made for it.
  EXPECT_EQ(w.network->connections().size(), 3u);
  EXPECT_EQ(w.network->links().size(), 1u);
  EXPECT_EQ(workspaceToText(*w.network, registry), original);

  // It never runs, and what depends on it says so instead of crashing.
  EvaluationContext ctx;
  Evaluator(*w.network).evaluate(ctx);
  EXPECT_EQ(placeholder->stats().runCount, 0u);
  EXPECT_FALSE(w.network->find("canvas")->status().isReady());

  // The plugin, loaded later: the real processor takes its place.
  loader.load(std::filesystem::path(VOXFLOW_PLUGIN_DIR) / "libvoxflow-example-plugin.so", registryModules);
  const auto problems = replacePlaceholders(*w.network, registry);
  EXPECT_TRUE(problems.empty()) << problems.front().toString();
  Processor* real = w.network->find("invert");
  ASSERT_NE(real, nullptr);
  EXPECT_EQ(real->info().type, "ImageInvert");
  EXPECT_EQ(dynamic_cast<MissingProcessor*>(real), nullptr);
  // Its value came through the link from slice.position, saved and restored.
  EXPECT_EQ(real->property("amount")->toJson(), w.network->find("slice")->property("position")->toJson());
  EXPECT_EQ(real->editorData()["x"], 200);
  EXPECT_EQ(w.network->processors()[2].get(), real);  // in the same place
  EXPECT_EQ(w.network->connections().size(), 3u);
  EXPECT_EQ(workspaceToText(*w.network, registry), original);
}
