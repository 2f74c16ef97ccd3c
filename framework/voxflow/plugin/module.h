#pragma once
// The contract between Voxflow and a module: the unit of extension.
//
// A module has a name, a version, the modules it needs, and one
// registration function that adds whatever the module brings to a
// ModuleRegistry (module_registry.h): processors, volume readers, port
// kinds, property widgets for the editor, and workspace migrations for its
// own processor types. The standard set is six such modules
// (processors/<module>/module.cpp); a plugin library is one more, found at
// run time. Both go through PluginLoader::registerModule, one code path.
//
// A plugin library exports one C function,
//   extern "C" const voxflow::ModuleEntry* voxflow_module_entry();
// written with VOXFLOW_MODULE in one .cpp file:
//   VOXFLOW_MODULE("mymodule", 1, "what it adds", &registerMyModule)
//   VOXFLOW_MODULE("mymodule", 2, "what it adds", &registerMyModule, "volume")   // needs "volume"
// The loader reads abiVersion and cxxAbiTag before anything else (they stay
// the first two fields in every ABI), so a library built for another ABI is
// refused without running any of its code.
#include <cstdint>

namespace voxflow {

class ModuleRegistry;

// Bump whenever Processor, Port, Property, ModuleEntry or a registry a
// module fills change layout. Version 1 was the processor-only PluginEntry
// (Voxflow 0.2); version 2 is ModuleEntry (Voxflow 0.3).
inline constexpr std::uint32_t kPluginAbiVersion = 2;
// The compiler's C++ ABI: a plugin built by an incompatible compiler cannot
// share classes with us even when kPluginAbiVersion agrees.
inline constexpr std::uint32_t kCxxAbiTag = __GXX_ABI_VERSION;

struct ModuleEntry {
  std::uint32_t abiVersion;
  std::uint32_t cxxAbiTag;
  const char* name;         // short name, e.g. "example"; unique among loaded modules
  const char* description;  // one line
  // The version of what the module saves. Workspaces record it per module;
  // a workspace saved with an older version is upgraded by the module's
  // migrations (ModuleRegistry::addMigration) when it is loaded.
  int version;
  const char* const* requiredModules;  // names of modules that must be registered first; null-terminated, or null
  void (*registerModule)(ModuleRegistry& registry);
};

inline constexpr const char* kModuleEntrySymbol = "voxflow_module_entry";
// What plugins of ABI version 1 (Voxflow 0.2) exported: still looked up, so
// that such a plugin is refused with the version it was built for.
inline constexpr const char* kLegacyPluginEntrySymbol = "voxflow_plugin_entry";

}  // namespace voxflow

// VOXFLOW_MODULE(NAME, VERSION, DESCRIPTION, REGISTER_FUNCTION [, "required", "modules"...])
#define VOXFLOW_MODULE(NAME, VERSION, DESCRIPTION, REGISTER_FUNCTION, ...)                               \
  extern "C" __attribute__((visibility("default"))) const ::voxflow::ModuleEntry* voxflow_module_entry() { \
    static const char* const required[] = {__VA_ARGS__ __VA_OPT__(, ) nullptr};                        \
    static const ::voxflow::ModuleEntry entry{::voxflow::kPluginAbiVersion, ::voxflow::kCxxAbiTag, NAME,  \
                                              DESCRIPTION, VERSION, required, REGISTER_FUNCTION};       \
    return &entry;                                                                                       \
  }
