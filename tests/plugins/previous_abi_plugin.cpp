// A plugin built for the previous plugin ABI (version 1, Voxflow 0.2): it
// exports what VOXFLOW_PLUGIN made then, the processor-only PluginEntry
// under the name voxflow_plugin_entry, written out here because today's
// headers no longer declare it. The loader must refuse it with the version
// it was built for and how to rebuild it, and never call its register
// function.
#include <cstdint>
#include <cstdlib>

namespace {

struct PluginEntryVersion1 {  // the layout of Voxflow 0.2's voxflow::PluginEntry
  std::uint32_t abiVersion;
  std::uint32_t cxxAbiTag;
  const char* name;
  const char* description;
  void (*registerProcessors)(void* registry);
};

void registerNothing(void*) { std::abort(); }  // must never be called

}  // namespace

extern "C" __attribute__((visibility("default"))) const PluginEntryVersion1* voxflow_plugin_entry() {
  static const PluginEntryVersion1 entry{1, __GXX_ABI_VERSION, "old-plugin", "built against Voxflow 0.2",
                                         &registerNothing};
  return &entry;
}
