#pragma once
// The standard processors, as a plugin entry. Applications register them
// with PluginLoader::registerEntry(standardProcessorsEntry(), registry): the
// same path a plugin library's voxflow_plugin_entry takes.
#include "voxflow/plugin.h"

namespace voxflow {

const PluginEntry& standardProcessorsEntry();

}  // namespace voxflow
