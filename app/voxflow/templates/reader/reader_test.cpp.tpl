// Loads the built module beside the standard modules, as `voxflow` does, and
// reads a @EXT@ file through the application's readers: by extension, by
// content, and through a VolumeSource in a network. Replace the file this
// test writes with a small file of your format and its known values.
#include <gtest/gtest.h>

#include <fstream>

#include "standard_modules.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "voxflow/io/volume_file.h"
#include "voxflow/plugin/module_registry.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/ports/volume_port.h"

using namespace voxflow;

namespace {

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

// A 3 x 2 x 2 volume with values 0..11 (x fastest), spacing 1 x 1 x 2.5 mm.
std::filesystem::path writeSample(const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << "@MAGIC@\ndimensions 3 2 2\nspacing 1 1 2.5\n0 1 2 3 4 5 6 7 8 9 10 11\n";
  return path;
}

}  // namespace

TEST(@NAME@, TheModuleAddsTheReader) {
  Application app;
  const VolumeReader* reader = app.modules.volumeReaders().readerForExtension("x/sample@EXT@");
  ASSERT_NE(reader, nullptr);
  EXPECT_EQ(reader->info().name, "@SNAKE@");
  EXPECT_EQ(app.modules.volumeReaders().moduleOf(*reader), "@SNAKE@");
}

TEST(@NAME@, ReadsTheValuesAndTheSpacing) {
  Application app;
  const auto path = writeSample("@SNAKE@_sample@EXT@");
  const VolumeSequence seq = loadVolumeFile(app.modules.volumeReaders(), path);
  ASSERT_EQ(seq.size(), 1u);
  const Volume& v = *seq.step(0);
  EXPECT_EQ(v.dimensions(), glm::ivec3(3, 2, 2));
  EXPECT_FLOAT_EQ(v.spacing().z, 2.5f);
  for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(v.valueAt(i % 3, (i / 3) % 2, i / 6), i) << i;
  const auto header = describeVolumeFile(app.modules.volumeReaders(), path, {}, false);
  EXPECT_EQ(header["format"], "@SNAKE@");
  EXPECT_EQ(header["dimensions"], nlohmann::json({3, 2, 2}));
}

TEST(@NAME@, ABrokenFileIsAnErrorThatNamesIt) {
  Application app;
  const auto path = std::filesystem::temp_directory_path() / "@SNAKE@_short@EXT@";
  std::ofstream(path) << "@MAGIC@\ndimensions 3 2 2\nspacing 1 1 1\n0 1 2\n";
  try {
    loadVolumeFile(app.modules.volumeReaders(), path);
    ADD_FAILURE() << "a file with too few values was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(@NAME@, VolumeSourceReadsIt) {
  Application app;
  Network net;
  auto& source = net.add(app.modules.processors().create("VolumeSource"), "source");
  auto& sink = static_cast<VolumeSink&>(net.add(std::make_unique<VolumeSink>(), "sink"));
  net.connect("source.volume", "sink.volume");
  EXPECT_FALSE(source.property("source")->fromJson("file"));
  EXPECT_FALSE(source.property("file")->fromJson(writeSample("@SNAKE@_source@EXT@").string()));
  EvaluationContext ctx;
  Evaluator(net).evaluate(ctx);
  ASSERT_TRUE(sink.last) << source.status().toString();
  EXPECT_EQ(sink.last->dimensions(), glm::ivec3(3, 2, 2));
}
