#pragma once
// Which processors are selected, by id (ids survive undo; pointers would
// not). View state of the editor, never saved.
#include <algorithm>
#include <string>
#include <vector>

#include "voxflow/graph/network.h"

namespace voxflow::editor {

class Selection {
 public:
  const std::vector<std::string>& ids() const { return ids_; }
  bool empty() const { return ids_.empty(); }
  bool contains(const std::string& id) const { return std::find(ids_.begin(), ids_.end(), id) != ids_.end(); }
  void clear() { ids_.clear(); }
  void set(const std::string& id) { ids_.assign(1, id); }
  void add(const std::string& id) {
    if (!contains(id)) ids_.push_back(id);
  }
  void toggle(const std::string& id) {
    if (contains(id)) ids_.erase(std::find(ids_.begin(), ids_.end(), id));
    else ids_.push_back(id);
  }
  // The processor whose properties the panel shows: the last one selected.
  Processor* primary(const Network& net) const { return ids_.empty() ? nullptr : net.find(ids_.back()); }
  // Drops ids that are no longer in the network.
  void prune(const Network& net) {
    std::erase_if(ids_, [&](const std::string& id) { return net.find(id) == nullptr; });
  }

 private:
  std::vector<std::string> ids_;
};

}  // namespace voxflow::editor
