#include "voxflow/graph/port.h"

#include "voxflow/graph/processor.h"

namespace voxflow {

std::string Port::path() const { return (owner_ ? owner_->id() : std::string("?")) + "." + name_; }

bool Inport::hasData() const {
  if (connections_.empty()) return false;
  for (auto* o : connections_)
    if (!o->hasData()) return false;
  return true;
}

bool Inport::hasChanged() const {
  if (!everSeen_ || seen_.size() != connections_.size()) return true;
  for (std::size_t i = 0; i < connections_.size(); ++i)
    if (seen_[i].from != connections_[i] || seen_[i].version != connections_[i]->version()) return true;
  return false;
}

void Inport::markSeen() {
  seen_.clear();
  for (auto* o : connections_) seen_.push_back({o, o->version()});
  everSeen_ = true;
}

}  // namespace voxflow
