#pragma once
// A composite saved to a file of its own becomes a processor type, made
// without C++:
//
//   {"format": "voxflow-composite", "version": 1,
//    "type": "HeartEdges", "display_name": "Heart edges", "category": "Composite",
//    "description": "...",
//    "composite": {"network": ..., "inports": ..., "outports": ..., "properties": [...]},
//    "properties": {...the exposed values it starts with...}}
//
// The editor saves one from a selected Composite and registers it at once;
// the CLI and the editor register the files named with --plugin (a
// `.composite.json` file is a composite, not a library) and those in the
// plugin folders.
#include <filesystem>
#include <string>

#include "voxflow/plugin/processor_registry.h"

namespace voxflow {

class Composite;

inline constexpr const char* kCompositeFormat = "voxflow-composite";

struct CompositeTypeInfo {
  std::string type;  // letters and digits, not a type the registry has
  std::string displayName;
  std::string description;
};

// Atomic. Throws std::runtime_error.
void saveCompositeFile(const Composite& composite, const CompositeTypeInfo& info, const ProcessorRegistry& registry,
                       const std::filesystem::path& file);
// Registers the file's type; throws std::runtime_error naming the file and
// every problem (a type already registered, an inside that does not load).
void registerCompositeFile(ProcessorRegistry& registry, const std::filesystem::path& file);
// Whether `file` names a composite file (by its name: *.composite.json).
bool isCompositeFile(const std::filesystem::path& file);

}  // namespace voxflow
