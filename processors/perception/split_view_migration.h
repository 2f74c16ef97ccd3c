#pragma once
// The perception module's migration from version 0 (workspace format 1):
// SplitView owns its side renderer, MotionEdges names its slice properties
// like SliceRenderer's. See split_view_migration.cpp.
#include <nlohmann/json.hpp>

namespace voxflow {

void splitViewOwnsItsSideRenderer(nlohmann::json& workspace);

}  // namespace voxflow
