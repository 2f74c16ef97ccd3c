#pragma once
// A property link keeps two properties of different processors equal: a
// change of `from` is copied to `to`, and back when `bidirectional`. Links
// are stored in the network by processor and property id.
#include <string>

namespace voxflow {

struct PropertyPath {
  std::string processor;
  std::string property;
  std::string toString() const { return processor + "." + property; }
  bool operator==(const PropertyPath&) const = default;
};

struct PropertyLink {
  PropertyPath from;
  PropertyPath to;
  bool bidirectional = false;
  bool operator==(const PropertyLink&) const = default;
};

}  // namespace voxflow
