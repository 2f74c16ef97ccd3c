// The voxtext module, loaded from the built plugin into an application's
// module registry beside the standard modules: its reader is in the
// registry under its module, VolumeSource reads its format, and a
// workspace saved with version 1 of the module opens upgraded.
#include <gtest/gtest.h>

#include "standard_modules.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "voxflow/plugin/module_registry.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;

namespace {

const std::filesystem::path kExample = EXAMPLE_DIR;

class VolumeSink : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"VolumeSink", "Volume Sink", "Test", "Keeps a volume.", true};
  VolumeSink() : Processor(processorInfo) { addPort(in); }
  VolumeInport in{"volume"};
  std::shared_ptr<const Volume> last;

 protected:
  void process(EvaluationContext&) override { last = in.data(); }
};

struct Application {
  ModuleRegistry modules;
  PluginLoader loader;
  Application() {
    registerStandardModules(loader, modules);
    loader.load(PLUGIN_FILE, modules);
  }
};

}  // namespace

TEST(Voxtext, TheModuleAddsItsReaderUnderItsName) {
  Application app;
  const auto* module = app.modules.findModule("voxtext");
  ASSERT_NE(module, nullptr);
  EXPECT_EQ(module->version, 2);
  const VolumeReader* reader = app.modules.volumeReaders().readerForExtension("x/scan.vxt");
  ASSERT_NE(reader, nullptr);
  EXPECT_EQ(reader->info().name, "voxtext");
  EXPECT_EQ(app.modules.volumeReaders().moduleOf(*reader), "voxtext");
  EXPECT_NE(app.modules.volumeReaders().extensionFilter().find(".vxt"), std::string::npos);
}

TEST(Voxtext, VolumeSourceReadsTheFormatAndVolumeScaleScalesIt) {
  Application app;
  Network net;
  auto& source = net.add(app.modules.processors().create("VolumeSource"), "source");
  auto& scale = net.add(app.modules.processors().create("VolumeScale"), "scale");
  auto& sink = static_cast<VolumeSink&>(net.add(std::make_unique<VolumeSink>(), "sink"));
  net.connect("source.volume", "scale.volume");
  net.connect("scale.volume", "sink.volume");
  EXPECT_FALSE(source.property("source")->fromJson("file"));
  EXPECT_FALSE(source.property("file")->fromJson((kExample / "scan.vxt").string()));
  EXPECT_FALSE(scale.property("factor")->fromJson(2.0));
  EvaluationContext ctx;
  Evaluator(net).evaluate(ctx);
  ASSERT_TRUE(sink.last) << source.status().toString() << " / " << scale.status().toString();
  EXPECT_EQ(sink.last->dimensions(), glm::ivec3(3, 2, 2));
  EXPECT_FLOAT_EQ(sink.last->spacing().z, 2.5f);
  for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(sink.last->valueAt(i % 3, (i / 3) % 2, i / 6), 2.0 * i) << i;
}

TEST(Voxtext, AWorkspaceOfVersionOneOpensUpgraded) {
  Application app;
  const auto loaded = loadWorkspace(kExample / "scaled-v1.json", app.modules.processors());
  for (const auto& p : loaded.problems) ADD_FAILURE() << p.toString();
  Processor* scale = loaded.network->find("scale");
  ASSERT_NE(scale, nullptr);
  EXPECT_EQ(scale->property("factor")->toJson(), 3.0) << "'gain' of version 1 is 'factor' now";
  // Saved again, it records the module's version and no longer says "gain".
  const auto saved = workspaceToJson(*loaded.network, app.modules.processors(), {kExample});
  EXPECT_EQ(saved["modules"]["voxtext"], 2);
  EXPECT_EQ(saved.dump().find("\"gain\""), std::string::npos) << saved.dump(2);
}
