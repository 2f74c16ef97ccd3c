#pragma once
// What help(handle) shows for a processor of a network: what it is, its
// ports with their data types and descriptions, and every property with its
// type, current value, default, range or options, unit and description.
// The package makes it the handle's __doc__ (voxflow/__init__.py), so
// help(), IPython's `rc?` and inspect.getdoc all show it.
#include <string>

#include "voxflow/graph/processor.h"

namespace voxflow::python {

std::string handleHelp(const Processor& processor);

}  // namespace voxflow::python
