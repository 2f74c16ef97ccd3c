#pragma once
// Workspaces: networks as JSON files.
//
//   {"format": "voxflow-workspace", "version": 1,
//    "processors": [{"id": "source", "type": "VolumeSource",
//                    "properties": {"phantom": "vessels"}, "editor": {"x": 40, "y": 80}}],
//    "connections": [["source.volume", "raycaster.volume"]],
//    "links": [{"from": "left.camera", "to": "right.camera", "both": true}],
//    "modules": {"volume": 1, "perception": 1},
//    "animation": {"duration": 4, "fps": 25, "tracks": [...]}}   (animation/animation.h)
//
// Processors are stored by stable id and type, properties by id and only
// when they differ from the default, file paths relative to the workspace
// file; "modules" records the version of each module whose processors are
// saved, so that a module's own migrations (ModuleRegistry::addMigration)
// upgrade what an older version of it saved. Loading collects every problem with where it is (a JSON pointer plus
// the processor and property) instead of stopping at the first, and builds
// what it can. Saving is atomic.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "voxflow/animation/animation.h"
#include "voxflow/graph/network.h"
#include "voxflow/workspace/serialize_context.h"

namespace voxflow {

class ProcessorRegistry;

inline constexpr const char* kWorkspaceFormat = "voxflow-workspace";
// 1: Voxflow 0.1; 2: SplitView owns its side renderer; 3: "modules".
inline constexpr int kWorkspaceVersion = 3;

struct Problem {
  std::string where;  // "/processors/2/properties/mode (processor 'raycaster', property 'mode')"
  std::string what;   // "'foo' is not an option (choose one of: dvr, mip, iso)"
  std::string toString() const { return where.empty() ? what : where + ": " + what; }
};

struct LoadedWorkspace {
  std::unique_ptr<Network> network;  // never null; holds what could be built
  std::vector<Problem> problems;
  // The "animation" section, checked against the network; absent when the
  // workspace has none.
  std::optional<animation::Animation> animation;
  bool ok() const { return problems.empty(); }
};

// Upgrades a workspace of format `fromVersion` to fromVersion + 1 in place.
// The format is the engine's (sections, their shapes); what a processor
// type saves is its module's, migrated by the module (ProcessorRegistry).
struct WorkspaceMigration {
  int fromVersion;
  std::function<void(nlohmann::json&)> upgrade;
};
// The engine's own format migrations.
const std::vector<WorkspaceMigration>& workspaceMigrations();
// Applies `migrations` until the workspace has kWorkspaceVersion; reports a
// version that is missing, newer than this program, or has no migration.
void migrateWorkspace(nlohmann::json& workspace, const std::vector<WorkspaceMigration>& migrations,
                      std::vector<Problem>& problems);
// The version of `module` a workspace was saved with: its "modules" entry;
// without one, version 0 for a format-1 file (older than every module's
// first version) and 1 otherwise.
int savedModuleVersion(const nlohmann::json& workspace, std::string_view module);
// Runs each module's migrations (registry.moduleVersions()) from the
// version the workspace was saved with to the module's current one, and
// records the current versions. A workspace saved by a newer version of a
// module than this program has is a problem (update the module).
void migrateModules(nlohmann::json& workspace, const ProcessorRegistry& registry, std::vector<Problem>& problems);

LoadedWorkspace loadWorkspace(const std::filesystem::path& file, const ProcessorRegistry& registry);
// `source` names the input in messages (a file name, "<editor>").
LoadedWorkspace workspaceFromJson(const nlohmann::json& workspace, const ProcessorRegistry& registry,
                                  const SerializeContext& ctx = {});
LoadedWorkspace workspaceFromText(std::string_view text, const ProcessorRegistry& registry,
                                  const SerializeContext& ctx = {});

// `animation`, when given, is saved as the "animation" section.
nlohmann::ordered_json workspaceToJson(const Network& network, const ProcessorRegistry& registry,
                                       const SerializeContext& ctx = {},
                                       const animation::Animation* animation = nullptr);
std::string workspaceToText(const Network& network, const ProcessorRegistry& registry,
                            const SerializeContext& ctx = {}, const animation::Animation* animation = nullptr);
class Composite;
// A generic composite's inside as JSON ({"network", "inports", "outports",
// "properties"}, see composite.h), and back: builds the inside of an empty
// Composite and reports every problem.
nlohmann::ordered_json compositeToJson(const Composite& composite, const ProcessorRegistry& registry,
                                       const SerializeContext& ctx = {});
std::vector<Problem> loadComposite(Composite& composite, const nlohmann::json& definition,
                                   const ProcessorRegistry& registry, const SerializeContext& ctx = {});

// Turns every placeholder (MissingProcessor) whose type `registry` now knows
// into the real processor, with the placeholder's properties, editor data,
// connections and links. Returns what did not fit (a property the real type
// lacks, a port it does not have).
std::vector<Problem> replacePlaceholders(Network& network, const ProcessorRegistry& registry,
                                         const SerializeContext& ctx = {});

// Atomic: the previous file survives any failure. Throws std::runtime_error.
void saveWorkspace(const Network& network, const ProcessorRegistry& registry, const std::filesystem::path& file,
                   const animation::Animation* animation = nullptr);

}  // namespace voxflow
