#pragma once
// The data types modules send through ports, by the name ports compare
// (DataTraits<T>::name(), generic_port.h). Ports of two libraries connect
// when the names agree, so a name must mean one C++ type: registering a
// name again for another type (or another size) is refused with both
// modules named.
#include <cstddef>
#include <string>
#include <vector>

namespace voxflow {

struct PortKind {
  std::string name;         // "Volume", "Image", ...
  std::string cxxType;      // typeid(T).name()
  std::size_t size = 0;     // sizeof(T): a different layout under the same name is refused
  std::string description;  // one line, for listings
  std::string module;       // who registered it
};

class PortKindRegistry {
 public:
  // Throws std::runtime_error for a clash; the same type again is a no-op.
  void add(PortKind kind);
  const PortKind* find(std::string_view name) const;
  const std::vector<PortKind>& all() const { return kinds_; }
  void removeModule(std::string_view module);

 private:
  std::vector<PortKind> kinds_;
};

}  // namespace voxflow
