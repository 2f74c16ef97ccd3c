#pragma once
// The contract between Voxflow and a plugin library.
//
// A plugin is a shared library that exports one C function,
//   extern "C" const voxflow::PluginEntry* voxflow_plugin_entry();
// (write VOXFLOW_PLUGIN("name", registerFunction) in one .cpp file). The
// loader calls it, checks abiVersion and the C++ ABI tag before touching
// anything else, then calls registerProcessors. The standard processors come
// through the same PluginEntry (processors/standard_processors.h), so the
// built-in set and a plugin are registered by one code path.
#include <cstdint>

namespace voxflow {

class ProcessorRegistry;

// Bump whenever Processor, Port, Property or PluginEntry change layout.
inline constexpr std::uint32_t kPluginAbiVersion = 1;
// The compiler's C++ ABI: a plugin built by an incompatible compiler cannot
// share classes with us even when kPluginAbiVersion agrees.
inline constexpr std::uint32_t kCxxAbiTag = __GXX_ABI_VERSION;

struct PluginEntry {
  std::uint32_t abiVersion;
  std::uint32_t cxxAbiTag;
  const char* name;         // short name, e.g. "example"
  const char* description;  // one line
  void (*registerProcessors)(ProcessorRegistry& registry);
};

inline constexpr const char* kPluginEntrySymbol = "voxflow_plugin_entry";

}  // namespace voxflow

#define VOXFLOW_PLUGIN(NAME, DESCRIPTION, REGISTER_FUNCTION)                                       \
  extern "C" __attribute__((visibility("default"))) const ::voxflow::PluginEntry*                  \
  voxflow_plugin_entry() {                                                                         \
    static const ::voxflow::PluginEntry entry{::voxflow::kPluginAbiVersion, ::voxflow::kCxxAbiTag, \
                                              NAME, DESCRIPTION, REGISTER_FUNCTION};               \
    return &entry;                                                                                 \
  }
