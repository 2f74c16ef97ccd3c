// libFuzzer target for composite files (*.composite.json, see
// framework/voxflow/composite/composite_file.h): any bytes must register a
// processor type or be refused with a std::exception naming the file, never
// a crash, a hang or unbounded memory. A type that registers is also made
// into a processor, as the editor and the CLI do when a workspace uses it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>

#include "fuzz_input_file.h"
#include "test_processors.h"
#include "voxflow/composite/composite_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = voxflow::fuzz::writeInput(data, size, "input.composite.json");
  voxflow::ProcessorRegistry registry;  // fresh: each input may name the same type
  voxflow::test::registerTestProcessors(registry);
  const std::size_t before = registry.all().size();
  try {
    voxflow::registerCompositeFile(registry, path);
  } catch (const std::exception&) {
    return 0;
  }
  if (registry.all().size() != before + 1) std::abort();  // registered means one new type
  for (const auto* type : registry.all()) {
    if (type->origin != "composite file") continue;
    try {
      (void)registry.create(type->info->type);
    } catch (const std::exception&) {
    }
  }
  return 0;
}
