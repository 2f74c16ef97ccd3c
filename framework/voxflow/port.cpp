#include "voxflow/port.h"

#include "voxflow/processor.h"

namespace voxflow {

std::string Port::path() const { return (owner_ ? owner_->id() : std::string("?")) + "." + name_; }

bool Inport::hasData() const {
  if (connections_.empty()) return false;
  for (auto* o : connections_)
    if (!o->hasData()) return false;
  return true;
}

}  // namespace voxflow
