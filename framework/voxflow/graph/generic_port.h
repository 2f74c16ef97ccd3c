#pragma once
// Ports whose data type is chosen at run time, by name: the relays of a
// composite processor (its inside sees the data its outer inport gets) and
// the ports of a placeholder for a processor type that is not loaded. They
// connect to typed ports of the same data type name like any other, because
// Outport holds data type-erased (see data_port.h).
#include <string>

#include "voxflow/graph/port.h"

namespace voxflow {

class GenericOutport : public Outport {
 public:
  GenericOutport(std::string name, std::string dataType, glm::vec3 color, std::string description = {})
      : Outport(std::move(name), std::move(description)), type_(std::move(dataType)), color_(color) {}
  std::string_view dataType() const override { return type_; }
  glm::vec3 dataColor() const override { return color_; }

 private:
  std::string type_;
  glm::vec3 color_;
};

class GenericInport : public Inport {
 public:
  GenericInport(std::string name, std::string dataType, glm::vec3 color, std::string description = {},
                bool optional = false, Kind kind = Kind::Single)
      : Inport(std::move(name), std::move(description), optional, kind), type_(std::move(dataType)), color_(color) {}
  std::string_view dataType() const override { return type_; }
  glm::vec3 dataColor() const override { return color_; }
  // The data of the first connection, or null.
  const std::shared_ptr<const void>& anyData() const {
    static const std::shared_ptr<const void> none;
    return connections().empty() ? none : connections().front()->anyData();
  }

 private:
  std::string type_;
  glm::vec3 color_;
};

}  // namespace voxflow
