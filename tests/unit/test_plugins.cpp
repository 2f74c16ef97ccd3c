#include <gtest/gtest.h>

#include <fstream>

#include "standard_processors.h"
#include "voxflow/network.h"
#include "voxflow/plugin_loader.h"
#include "voxflow/processor_registry.h"

using namespace voxflow;

namespace {
const std::filesystem::path kPluginDir = VOXFLOW_PLUGIN_DIR;
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Plugins, TheExamplePluginLoadsAtRunTimeAndItsProcessorWorks) {
  ProcessorRegistry registry;
  PluginLoader loader;
  loader.registerEntry(standardProcessorsEntry(), registry);
  ASSERT_EQ(registry.find("ImageInvert"), nullptr);
  loader.load(kPluginDir / "libvoxflow-example-plugin.so", registry);
  const auto* entry = registry.find("ImageInvert");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->origin, "example");
  EXPECT_EQ(entry->info->category, "Image Operation");
  auto proc = registry.create("ImageInvert");
  ASSERT_TRUE(proc);
  EXPECT_NE(proc->inport("image"), nullptr);
  EXPECT_EQ(proc->outport("image")->dataType(), "Image");
  // It connects to standard processors: the data type names agree across libraries.
  Network net;
  auto& inv = net.add(std::move(proc), "invert");
  auto& canvas = net.add(registry.create("Canvas"), "canvas");
  EXPECT_NO_THROW(net.connect(*inv.outport("image"), *canvas.inport("image")));
  ASSERT_EQ(loader.plugins().size(), 2u);
  EXPECT_EQ(loader.plugins()[1].name, "example");
}

TEST(Plugins, AnAbiMismatchIsRefusedWithBothVersions) {
  ProcessorRegistry registry;
  PluginLoader loader;
  auto message = errorOf([&] { loader.load(kPluginDir / "libvoxflow-bad-abi-plugin.so", registry); });
  EXPECT_NE(message.find("ABI version " + std::to_string(kPluginAbiVersion + 41)), std::string::npos) << message;
  EXPECT_NE(message.find("version " + std::to_string(kPluginAbiVersion)), std::string::npos) << message;
  EXPECT_NE(message.find("rebuild"), std::string::npos) << message;
  EXPECT_TRUE(registry.all().empty());
}

TEST(Plugins, ALibraryWithoutTheEntrySymbolIsRefused) {
  ProcessorRegistry registry;
  PluginLoader loader;
  auto message = errorOf([&] { loader.load(kPluginDir / "libvoxflow-no-entry-plugin.so", registry); });
  EXPECT_NE(message.find("voxflow_plugin_entry"), std::string::npos) << message;
  EXPECT_NE(message.find("not a Voxflow plugin"), std::string::npos) << message;
}

TEST(Plugins, MissingAndNonLibraryFilesAreRefused) {
  ProcessorRegistry registry;
  PluginLoader loader;
  EXPECT_NE(errorOf([&] { loader.load("/nonexistent/libfoo.so", registry); }).find("does not exist"),
            std::string::npos);
  auto text = std::filesystem::temp_directory_path() / "voxflow-not-a-library.so";
  { std::ofstream(text) << "hello"; }
  EXPECT_NE(errorOf([&] { loader.load(text, registry); }).find("cannot load plugin"), std::string::npos);
  std::filesystem::remove(text);
}

TEST(Plugins, LoadingTheSamePluginTwiceIsRefused) {
  ProcessorRegistry registry;
  PluginLoader loader;
  loader.load(kPluginDir / "libvoxflow-example-plugin.so", registry);
  auto message = errorOf([&] { loader.load(kPluginDir / "libvoxflow-example-plugin.so", registry); });
  EXPECT_NE(message.find("already loaded"), std::string::npos) << message;
}

TEST(Plugins, APluginFolderLoadsEveryLibraryAndReportsTheBadOnes) {
  ProcessorRegistry registry;
  PluginLoader loader;
  auto errors = loader.loadDirectory(kPluginDir, registry);
  EXPECT_NE(registry.find("ImageInvert"), nullptr);
  EXPECT_GE(errors.size(), 2u);  // the bad-ABI and no-entry fixtures
}

TEST(Plugins, AWrongCompilerTagIsRefusedWithBothTags) {
  ProcessorRegistry registry;
  PluginLoader loader;
  auto message = errorOf([&] { loader.load(kPluginDir / "libvoxflow-bad-compiler-plugin.so", registry); });
  EXPECT_NE(message.find("C++ ABI " + std::to_string(kCxxAbiTag + 7)), std::string::npos) << message;
  EXPECT_NE(message.find(std::to_string(kCxxAbiTag)), std::string::npos) << message;
  EXPECT_NE(message.find("libvoxflow-bad-compiler-plugin.so"), std::string::npos) << message;
  EXPECT_TRUE(registry.all().empty());
}

// Registration that throws, a std::exception or anything else, is caught at
// the plugin boundary: the plugin is refused, what it registered before
// throwing is gone, and the loader goes on with the next plugin.
TEST(Plugins, ARegistrationThatThrowsIsRefusedAndLeavesNothingBehind) {
  struct Case {
    const char* file;
    const char* type;
    const char* reason;
  };
  for (const Case& c : {Case{"libvoxflow-throwing-plugin.so", "HalfRegistered", "failed on purpose"},
                        Case{"libvoxflow-throwing-non-std-plugin.so", "HalfRegisteredNonStd", "not a std::exception"}}) {
    SCOPED_TRACE(c.file);
    ProcessorRegistry registry;
    PluginLoader loader;
    const auto& record = loader.tryLoad(kPluginDir / c.file, registry, "test");
    EXPECT_EQ(record.state, PluginRecord::State::Refused);
    EXPECT_NE(record.reason.find(c.file), std::string::npos) << record.reason;
    EXPECT_NE(record.reason.find("failed to register"), std::string::npos) << record.reason;
    EXPECT_NE(record.reason.find(c.reason), std::string::npos) << record.reason;
    EXPECT_EQ(registry.find(c.type), nullptr);
    EXPECT_TRUE(loader.plugins().empty());
    // The loader is still usable.
    EXPECT_EQ(loader.tryLoad(kPluginDir / "libvoxflow-example-plugin.so", registry, "test").state,
              PluginRecord::State::Loaded);
    EXPECT_NE(registry.find("ImageInvert"), nullptr);
  }
}

TEST(Plugins, ATypeConflictKeepsTheFirstAndNamesBothFiles) {
  ProcessorRegistry registry;
  PluginLoader loader;
  loader.load(kPluginDir / "libvoxflow-example-plugin.so", registry);
  const auto& record = loader.tryLoad(kPluginDir / "libvoxflow-conflicting-plugin.so", registry, "test");
  // The plugin loads; only its clashing type is refused.
  EXPECT_EQ(record.state, PluginRecord::State::Loaded) << record.reason;
  ASSERT_EQ(record.conflicts.size(), 1u);
  const std::string& message = record.conflicts.front();
  EXPECT_NE(message.find("'ImageInvert'"), std::string::npos) << message;
  EXPECT_NE(message.find("libvoxflow-example-plugin.so"), std::string::npos) << message;
  EXPECT_NE(message.find("libvoxflow-conflicting-plugin.so"), std::string::npos) << message;
  EXPECT_NE(message.find("keeping the first"), std::string::npos) << message;
  EXPECT_EQ(registry.find("ImageInvert")->origin, "example");
  EXPECT_EQ(registry.find("ImageInvert")->file.filename(), "libvoxflow-example-plugin.so");
  ASSERT_NE(registry.find("ConflictProbe"), nullptr);
  EXPECT_EQ(registry.find("ConflictProbe")->origin, "conflicting");
  EXPECT_EQ(record.types, std::vector<std::string>{"ConflictProbe"});
}

TEST(Plugins, EveryFileIsRecordedWithItsOutcome) {
  ProcessorRegistry registry;
  PluginLoader loader;
  loader.tryLoad(kPluginDir / "libvoxflow-example-plugin.so", registry, "a");
  loader.tryLoad(kPluginDir / "libvoxflow-bad-abi-plugin.so", registry, "b");
  loader.tryLoad("/nonexistent/libnothing.so", registry, "c");
  ASSERT_EQ(loader.records().size(), 3u);
  EXPECT_EQ(loader.records()[0].state, PluginRecord::State::Loaded);
  EXPECT_EQ(loader.records()[0].name, "example");
  EXPECT_EQ(loader.records()[0].types, std::vector<std::string>{"ImageInvert"});
  EXPECT_EQ(loader.records()[0].foundIn, "a");
  EXPECT_EQ(loader.records()[1].state, PluginRecord::State::Refused);
  EXPECT_EQ(loader.records()[1].name, "bad-abi");
  EXPECT_NE(loader.records()[2].reason.find("does not exist"), std::string::npos);
  EXPECT_NE(loader.records()[2].reason.find("/nonexistent/libnothing.so"), std::string::npos);
}
