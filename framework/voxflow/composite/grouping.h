#pragma once
// Grouping processors into a composite and taking one apart again: the
// editor's "group" and "ungroup", as operations on the network so that the
// editor, scripts and tests share them.
//
// Grouping moves the processors inside a new Composite (composite.h):
// connections between them stay inside; a connection from outside becomes
// an exposed inport (one per outside outport, feeding every inner inport it
// fed), one to outside an exposed outport (one per inner outport); a link
// that crosses the border links the exposed inner property; the members'
// properties are exposed too (the first of each id). Ungrouping
// does the reverse. Both refuse (NetworkError) what they cannot do without
// loss, and change nothing then.
#include <string>
#include <vector>

#include "voxflow/graph/network.h"

namespace voxflow {

class Composite;

// `compositeId` empty: one is chosen ("composite", "composite2", ...).
Composite& groupIntoComposite(Network& net, const std::vector<std::string>& ids, const std::string& compositeId = {});
// Returns the ids the inner processors have in `net` (an inner id already
// taken outside gets a new one).
std::vector<std::string> ungroupComposite(Network& net, const std::string& id);

}  // namespace voxflow
