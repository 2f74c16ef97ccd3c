#include <gtest/gtest.h>

#include <fstream>

#include "standard_modules.h"
#include "voxflow/graph/network.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/plugin/processor_registry.h"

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
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  registerStandardModules(loader, registryModules);
  ASSERT_EQ(registry.find("ImageInvert"), nullptr);
  loader.load(kPluginDir / "libvoxflow-example-plugin.so", registryModules);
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
  // Seven standard modules, then the plugin's.
  ASSERT_EQ(registryModules.modules().size(), 8u);
  EXPECT_EQ(registryModules.modules().back().name, "example");
  EXPECT_EQ(registryModules.modules().back().file.filename(), "libvoxflow-example-plugin.so");
}

TEST(Plugins, AnAbiMismatchIsRefusedWithBothVersions) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  auto message = errorOf([&] { loader.load(kPluginDir / "libvoxflow-bad-abi-plugin.so", registryModules); });
  EXPECT_NE(message.find("ABI version " + std::to_string(kPluginAbiVersion + 41)), std::string::npos) << message;
  EXPECT_NE(message.find("version " + std::to_string(kPluginAbiVersion)), std::string::npos) << message;
  EXPECT_NE(message.find("rebuild"), std::string::npos) << message;
  EXPECT_TRUE(registry.all().empty());
}

TEST(Plugins, APluginBuiltForThePreviousAbiIsRefusedWithHowToRebuild) {
  ModuleRegistry registryModules;
  PluginLoader loader;
  const auto& record = loader.tryLoad(kPluginDir / "libvoxflow-previous-abi-plugin.so", registryModules, "test");
  EXPECT_EQ(record.state, PluginRecord::State::Refused);
  const std::string& message = record.reason;
  EXPECT_NE(message.find("libvoxflow-previous-abi-plugin.so"), std::string::npos) << message;
  EXPECT_NE(message.find("built for plugin ABI version 1 (Voxflow 0.2"), std::string::npos) << message;
  EXPECT_NE(message.find("this Voxflow has plugin ABI version " + std::to_string(kPluginAbiVersion)),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("VOXFLOW_MODULE"), std::string::npos) << message;
  EXPECT_NE(message.find("find_package(voxflow 0.3)"), std::string::npos) << message;
  EXPECT_TRUE(registryModules.modules().empty());  // and its register function never ran (it aborts)
}

TEST(Plugins, AModuleNeedingAMissingModuleIsRefused) {
  ModuleRegistry modules;
  PluginLoader loader;
  // The volume module needs base and phantoms.
  const std::string message = errorOf([&] { loader.registerModule(volumeModule(), modules); });
  EXPECT_NE(message.find("module 'volume' needs module 'base'"), std::string::npos) << message;
  EXPECT_TRUE(modules.modules().empty());
  EXPECT_TRUE(modules.processors().all().empty());
}

TEST(Plugins, AStandardModuleListsWhatItAddsUnderItsName) {
  ModuleRegistry modules;
  PluginLoader loader;
  registerStandardModules(loader, modules);
  std::vector<std::string> names;
  for (const auto& m : modules.modules()) names.push_back(m.name);
  EXPECT_EQ(names, (std::vector<std::string>{"base", "phantoms", "volume", "perception", "geometry", "medical_io",
                                               "labels"}));
  EXPECT_EQ(modules.processors().find("RayCaster")->origin, "volume");
  EXPECT_EQ(modules.processors().find("LabelRenderer")->origin, "labels");
  EXPECT_EQ(modules.processors().find("MotionEdges")->origin, "perception");
  EXPECT_EQ(modules.processors().find("MeshSource")->origin, "geometry");
  EXPECT_TRUE(modules.processors().find("Canvas")->builtIn);
  ASSERT_FALSE(modules.volumeReaders().readers().empty());
  for (const auto& r : modules.volumeReaders().readers())
    EXPECT_EQ(modules.volumeReaders().moduleOf(*r), "medical_io") << r->info().name;
  ASSERT_NE(modules.portKinds().find("Volume"), nullptr);
  EXPECT_EQ(modules.portKinds().find("Volume")->module, "base");
  EXPECT_EQ(modules.portKinds().find("Mesh")->module, "geometry");
}

TEST(Plugins, APortKindNamedAlikeForAnotherTypeIsRefusedNamingBothModules) {
  PortKindRegistry kinds;
  kinds.add({"Volume", "N7voxflow6VolumeE", 96, "", "base"});
  kinds.add({"Volume", "N7voxflow6VolumeE", 96, "", "base"});  // the same type again: fine
  try {
    kinds.add({"Volume", "N5other6VolumeE", 16, "", "other"});
    ADD_FAILURE() << "a clash was accepted";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("module 'other'"), std::string::npos) << message;
    EXPECT_NE(message.find("module 'base'"), std::string::npos) << message;
  }
  EXPECT_EQ(kinds.all().size(), 1u);
}

TEST(Plugins, ALibraryWithoutTheEntrySymbolIsRefused) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  auto message = errorOf([&] { loader.load(kPluginDir / "libvoxflow-no-entry-plugin.so", registryModules); });
  EXPECT_NE(message.find("voxflow_module_entry"), std::string::npos) << message;
  EXPECT_NE(message.find("not a Voxflow plugin"), std::string::npos) << message;
}

TEST(Plugins, MissingAndNonLibraryFilesAreRefused) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  EXPECT_NE(errorOf([&] { loader.load("/nonexistent/libfoo.so", registryModules); }).find("does not exist"),
            std::string::npos);
  auto text = std::filesystem::temp_directory_path() / "voxflow-not-a-library.so";
  { std::ofstream(text) << "hello"; }
  EXPECT_NE(errorOf([&] { loader.load(text, registryModules); }).find("cannot load plugin"), std::string::npos);
  std::filesystem::remove(text);
}

TEST(Plugins, LoadingTheSamePluginTwiceIsRefused) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  loader.load(kPluginDir / "libvoxflow-example-plugin.so", registryModules);
  auto message = errorOf([&] { loader.load(kPluginDir / "libvoxflow-example-plugin.so", registryModules); });
  EXPECT_NE(message.find("already loaded"), std::string::npos) << message;
}

TEST(Plugins, APluginFolderLoadsEveryLibraryAndReportsTheBadOnes) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  auto errors = loader.loadDirectory(kPluginDir, registryModules);
  EXPECT_NE(registry.find("ImageInvert"), nullptr);
  EXPECT_GE(errors.size(), 2u);  // the bad-ABI and no-entry fixtures
}

TEST(Plugins, AWrongCompilerTagIsRefusedWithBothTags) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  auto message = errorOf([&] { loader.load(kPluginDir / "libvoxflow-bad-compiler-plugin.so", registryModules); });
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
    ModuleRegistry registryModules;
    ProcessorRegistry& registry = registryModules.processors();
    PluginLoader loader;
    const auto& record = loader.tryLoad(kPluginDir / c.file, registryModules, "test");
    EXPECT_EQ(record.state, PluginRecord::State::Refused);
    EXPECT_NE(record.reason.find(c.file), std::string::npos) << record.reason;
    EXPECT_NE(record.reason.find("failed to register"), std::string::npos) << record.reason;
    EXPECT_NE(record.reason.find(c.reason), std::string::npos) << record.reason;
    EXPECT_EQ(registry.find(c.type), nullptr);
    EXPECT_TRUE(registryModules.modules().empty());
    // The loader is still usable.
    EXPECT_EQ(loader.tryLoad(kPluginDir / "libvoxflow-example-plugin.so", registryModules, "test").state,
              PluginRecord::State::Loaded);
    EXPECT_NE(registry.find("ImageInvert"), nullptr);
  }
}

TEST(Plugins, ATypeConflictKeepsTheFirstAndNamesBothFiles) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  loader.load(kPluginDir / "libvoxflow-example-plugin.so", registryModules);
  const auto& record = loader.tryLoad(kPluginDir / "libvoxflow-conflicting-plugin.so", registryModules, "test");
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
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  loader.tryLoad(kPluginDir / "libvoxflow-example-plugin.so", registryModules, "a");
  loader.tryLoad(kPluginDir / "libvoxflow-bad-abi-plugin.so", registryModules, "b");
  loader.tryLoad("/nonexistent/libnothing.so", registryModules, "c");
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

// Two plugins' structs named alike ("Thing"), of different layouts: each
// module's processors register their ports' types, so the second module is
// refused naming both, where its ports would otherwise have connected to the
// first's (same name) and read its data as the wrong struct.
namespace clash_a {
struct Thing {
  int count;
};
}  // namespace clash_a
namespace clash_b {
struct Thing {
  double values[4];
};
}  // namespace clash_b
template <>
struct voxflow::DataTraits<clash_a::Thing> {
  static std::string_view name() { return "Thing"; }
  static glm::vec3 color() { return glm::vec3(1.0f); }
};
template <>
struct voxflow::DataTraits<clash_b::Thing> {
  static std::string_view name() { return "Thing"; }
  static glm::vec3 color() { return glm::vec3(1.0f); }
};

namespace {

template <class T>
class ThingSource : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{std::is_same_v<T, clash_a::Thing> ? "ThingSourceA" : "ThingSourceB",
                                                  "Thing source", "Test", "Makes a Thing"};
  ThingSource() : Processor(processorInfo) { addPort(out_); }
  void process(EvaluationContext&) override {}

 private:
  DataOutport<T> out_{"thing"};
};

}  // namespace

TEST(Plugins, PortTypesNamedAlikeInTwoModulesAreRefusedWhenTheyAreDifferentStructs) {
  ModuleRegistry modules;
  modules.beginModule({"plugin_a", "", 1, {}, "liba.so", false});
  modules.addProcessor<ThingSource<clash_a::Thing>>();
  modules.endModule();
  ASSERT_NE(modules.portKinds().find("Thing"), nullptr);
  EXPECT_EQ(modules.portKinds().find("Thing")->module, "plugin_a");
  EXPECT_EQ(modules.portKinds().find("Thing")->size, sizeof(clash_a::Thing));
  modules.beginModule({"plugin_b", "", 1, {}, "libb.so", false});
  try {
    modules.addProcessor<ThingSource<clash_b::Thing>>();
    ADD_FAILURE() << "the clash was accepted";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'Thing' of module 'plugin_b'"), std::string::npos) << message;
    EXPECT_NE(message.find("module 'plugin_a'"), std::string::npos) << message;
  }
  modules.abandonModule();
  EXPECT_EQ(modules.portKinds().find("Thing")->module, "plugin_a");  // the first stays
  // The standard modules register their types through their processors too,
  // and keep the descriptions their addPortKind gives.
  ModuleRegistry standard;
  PluginLoader loader;
  registerStandardModules(loader, standard);
  ASSERT_NE(standard.portKinds().find("Volume"), nullptr);
  EXPECT_EQ(standard.portKinds().find("Volume")->module, "base");
  EXPECT_FALSE(standard.portKinds().find("Volume")->description.empty());
}
