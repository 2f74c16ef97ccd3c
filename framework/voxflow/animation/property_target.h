#pragma once
// "processor.property" to the property of a network, the one rule for every
// place that sets a property by name (`--set`, animation tracks): the
// processor is looked up by id and asked for its property, so a composite's
// exposed properties resolve and links follow when the value is set.
#include <string>
#include <string_view>

namespace voxflow {

class Network;
class Property;

struct PropertyTarget {
  Property* property = nullptr;  // null when not found
  std::string error;             // why not: "no processor 'x' (the workspace has: a, b)"
};

PropertyTarget findPropertyTarget(const Network& network, std::string_view path);

}  // namespace voxflow
