#pragma once
// Restoring a workspace snapshot (undo/redo, autosave) onto the live
// network. Instead of building a new network, it changes the existing one
// through the Network API until it equals the snapshot: processors that are
// already there with the right type stay (with their cached results), so
// undoing a node move re-runs nothing and undoing a property edit re-runs
// only what depends on it.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "voxflow/graph/network.h"
#include "voxflow/plugin/processor_registry.h"
#include "voxflow/workspace/serialize_context.h"

namespace voxflow::editor {

// Makes `network` equal to `workspace` (workspace JSON as workspaceToJson
// writes it). Returns the problems met (a type no longer registered, a value
// refused); what could be restored is restored.
std::vector<std::string> applySnapshot(Network& network, const nlohmann::json& workspace,
                                       const ProcessorRegistry& registry, const SerializeContext& ctx);

}  // namespace voxflow::editor
