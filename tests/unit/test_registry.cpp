#include <gtest/gtest.h>

#include "standard_modules.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/plugin/processor_registry.h"

using namespace voxflow;

TEST(Registry, IsAnOrdinaryObjectAndRefusesDuplicates) {
  ModuleRegistry a, b;
  PluginLoader la, lb;
  registerStandardModules(la, a);
  EXPECT_FALSE(a.processors().all().empty());
  EXPECT_TRUE(b.processors().all().empty());  // no hidden global
  EXPECT_THROW(la.registerModule(baseModule(), a), PluginError);
  EXPECT_EQ(a.processors().create("NoSuchType"), nullptr);
}

// Every registered processor (standard and the example plugin's) can be
// created, reset every property to its default through JSON, describe
// itself, and be destroyed.
TEST(Registry, EveryProcessorCreatesSetsDefaultsAndDestroys) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  registerStandardModules(loader, registryModules);
  loader.load(std::filesystem::path(VOXFLOW_PLUGIN_DIR) / "libvoxflow-example-plugin.so", registryModules);
  ASSERT_GE(registry.all().size(), 2u);
  for (const auto* entry : registry.all()) {
    SCOPED_TRACE(entry->info->type);
    auto proc = entry->create();
    ASSERT_TRUE(proc);
    EXPECT_EQ(proc->info().type, entry->info->type);
    EXPECT_FALSE(entry->info->category.empty());
    EXPECT_FALSE(entry->info->description.empty());
    for (auto* prop : proc->properties()) {
      SCOPED_TRACE(prop->id());
      EXPECT_FALSE(prop->fromJson(prop->defaultJson())) << "its own default does not validate";
      EXPECT_TRUE(prop->isDefault());
      auto d = prop->describe();
      EXPECT_EQ(d["id"], prop->id());
      EXPECT_FALSE(d["type"].get<std::string>().empty());
    }
    for (auto* port : proc->inports()) EXPECT_FALSE(port->dataType().empty());
    for (auto* port : proc->outports()) EXPECT_FALSE(port->dataType().empty());
    proc.reset();
  }
}

TEST(Registry, AFactoryThatThrowsANonStdExceptionIsReportedWithTheType) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  static const ProcessorInfo info{"Thrower", "Thrower", "Test", "Its factory throws an int."};
  registry.setOrigin("foreign", "/plugins/libforeign.so");
  registry.add(info, []() -> std::unique_ptr<Processor> { throw 7; });
  try {
    registry.create("Thrower");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'Thrower'"), std::string::npos) << m;
    EXPECT_NE(m.find("/plugins/libforeign.so"), std::string::npos) << m;
    EXPECT_NE(m.find("not a std::exception"), std::string::npos) << m;
  }
}

TEST(Registry, AFactoryThatReturnsNullIsAnErrorNamingTheType) {
  ProcessorRegistry registry;
  static const ProcessorInfo info{"Nothing", "Nothing", "Test", "Its factory returns null."};
  registry.setOrigin("foreign", "/plugins/libforeign.so");
  registry.add(info, []() -> std::unique_ptr<Processor> { return nullptr; });
  for (int direct = 0; direct < 2; ++direct) {
    try {
      if (direct) registry.find("Nothing")->create();
      else registry.create("Nothing");
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("'Nothing' from module 'foreign' (/plugins/libforeign.so) made no processor"), std::string::npos)
          << m;
    }
  }
}

TEST(Registry, ASecondRegistrationOfATypeIsRecordedAndTheFirstKept) {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  static const ProcessorInfo a{"Twice", "Twice", "Test", "first"};
  static const ProcessorInfo b{"Twice", "Twice", "Test", "second"};
  registry.setOrigin("one", "/p/libone.so");
  EXPECT_TRUE(registry.add(a, [] { return std::unique_ptr<Processor>(); }));
  registry.setOrigin("two", "/p/libtwo.so");
  EXPECT_FALSE(registry.add(b, [] { return std::unique_ptr<Processor>(); }));
  EXPECT_EQ(registry.find("Twice")->info->description, "first");
  ASSERT_EQ(registry.conflicts().size(), 1u);
  const std::string m = registry.conflicts()[0].message();
  EXPECT_NE(m.find("/p/libone.so"), std::string::npos) << m;
  EXPECT_NE(m.find("/p/libtwo.so"), std::string::npos) << m;
}
