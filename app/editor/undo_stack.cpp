#include "undo_stack.h"

namespace voxflow::editor {

void UndoStack::reset(std::string state) {
  bytes_ = state.size();
  states_.assign(1, std::move(state));
  ids_.assign(1, nextId_++);
  index_ = 0;
}

bool UndoStack::push(std::string state) {
  if (!states_.empty() && states_[index_] == state) return false;
  while (states_.size() > index_ + 1) {  // what could be redone
    bytes_ -= states_.back().size();
    states_.pop_back();
    ids_.pop_back();
  }
  bytes_ += state.size();
  states_.push_back(std::move(state));
  ids_.push_back(nextId_++);
  while (states_.size() > 1 && (states_.size() > capacity_ || bytes_ > maxBytes_)) {
    bytes_ -= states_.front().size();
    states_.erase(states_.begin());
    ids_.erase(ids_.begin());
  }
  index_ = states_.size() - 1;
  return true;
}

std::optional<std::string> UndoStack::undo() {
  if (!canUndo()) return std::nullopt;
  return states_[--index_];
}

std::optional<std::string> UndoStack::redo() {
  if (!canRedo()) return std::nullopt;
  return states_[++index_];
}

}  // namespace voxflow::editor
