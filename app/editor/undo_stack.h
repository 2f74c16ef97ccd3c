#pragma once
// Undo/redo as whole-workspace snapshots (workspace JSON text), as Inviwo
// does: every recorded state is a complete workspace, so undo can never get
// out of step with the network, whatever the change was.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace voxflow::editor {

class UndoStack {
 public:
  // At most `capacity` states and `maxBytes` of them together (the oldest go
  // first; the current one always stays): a count alone let 200 snapshots
  // of a 50 MB workspace hold 10 GB.
  explicit UndoStack(std::size_t capacity = 200, std::size_t maxBytes = std::size_t(512) << 20)
      : capacity_(capacity), maxBytes_(maxBytes) {}

  // Forgets everything; `state` is the only, current state.
  void reset(std::string state);
  // Records `state` after the current one (dropping what could be redone)
  // unless it equals the current state. Returns whether it was recorded.
  bool push(std::string state);
  bool canUndo() const { return index_ > 0; }
  bool canRedo() const { return index_ + 1 < states_.size(); }
  // Steps back/forward and returns the state to restore, or nullopt.
  std::optional<std::string> undo();
  std::optional<std::string> redo();
  const std::string& current() const { return states_.at(index_); }

  // A counter that identifies the current state: equal values mean equal
  // states (the document compares it with the one it saved).
  std::size_t currentId() const { return ids_.at(index_); }
  std::size_t size() const { return states_.size(); }
  std::size_t bytes() const { return bytes_; }
  std::size_t index() const { return index_; }

 private:
  std::vector<std::string> states_;
  std::vector<std::size_t> ids_;
  std::size_t index_ = 0;
  std::size_t nextId_ = 0;
  std::size_t capacity_;
  std::size_t maxBytes_;
  std::size_t bytes_ = 0;  // of states_
};

}  // namespace voxflow::editor
