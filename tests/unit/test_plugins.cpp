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
