// libFuzzer target for workspaces (framework/voxflow/workspace/): any text
// must load into a network with problems listed, never a crash, a hang or
// unbounded memory. The processors are the core tests' small ones
// (tests/test_processors.h), so the input decides the graph, properties of
// every kind, links, composites defined inline, the time and editor
// sections and the migrations, with no GL.
//
// One more rule is checked: a workspace that loads without problems is
// saved, and what was saved loads again without problems (no value or
// connection written that cannot be read back).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <string_view>

#include "test_processors.h"
#include "voxflow/workspace/workspace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const voxflow::ProcessorRegistry registry = [] {
    voxflow::ProcessorRegistry r;
    voxflow::test::registerTestProcessors(r);
    return r;
  }();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const voxflow::LoadedWorkspace loaded = voxflow::workspaceFromText(text, registry);
    if (!loaded.ok()) return 0;
    const std::string saved = voxflow::workspaceToText(*loaded.network, registry);
    if (!voxflow::workspaceFromText(saved, registry).ok()) std::abort();  // saved but unreadable: a finding
  } catch (const std::exception&) {
    // Refused as a whole (not JSON, too deep, too big): also an answer.
  }
  return 0;
}
