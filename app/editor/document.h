#pragma once
// The open workspace: the framework's Network (the only graph state there
// is), the file it came from, its undo history and whether it has unsaved
// changes. Node positions are the processors' editorData() {"x", "y"}.
//
// Changes are made elsewhere (EditorActions, the property panel, canvas
// interaction), always through the Network / Property API; whoever makes one
// calls markChanged(), and commit() records an undo step at the next quiet
// moment (no button held, no widget being dragged), so that a slider drag
// is one step, not one per frame.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "log.h"
#include "undo_stack.h"
#include "voxflow/graph/network.h"
#include "voxflow/plugin/processor_registry.h"
#include "voxflow/workspace/serialize_context.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow::editor {

class Document {
 public:
  Document(const ProcessorRegistry& registry, Log& log);
  ~Document();

  // The workspace's network: what is evaluated and saved.
  Network& network() { return *network_; }
  const Network& network() const { return *network_; }
  // The network being edited: the workspace's, or the inside of a Composite
  // opened with enter() (composites inside composites nest). The network
  // view, the property panel and every EditorAction work on this one.
  Network& edited();
  // Opens the Composite `id` of the edited network for editing; throws
  // std::runtime_error for anything else (a C++ composite's inside is made
  // by its code). leave() goes up one level; false at the top.
  void enter(const std::string& id);
  bool leave();
  // The ids of the composites entered, outermost first (empty at the top).
  const std::vector<std::string>& editedPath() const { return editedPath_; }
  // Changes whenever network() is replaced by another object (new, open),
  // so views can drop what they cached about the old one.
  unsigned generation() const { return generation_; }

  const std::filesystem::path& path() const { return path_; }
  // Whether the workspace differs from its file (for an untitled one: from
  // the empty workspace; restored work always does): exactly that, compared
  // as saved text less the time step, so undoing back to the saved state
  // clears it, playing time does not set it and a cross-hair hover that
  // moved a saved position does. Compared at commit() and, while a change is
  // pending, by refreshDirtyWhilePending() (each frame; a few times a second).
  bool isDirty() const;
  void refreshDirtyWhilePending();
  // "mip.json* - Voxflow editor"
  std::string title() const;

  // Replaces the network by an empty one.
  void reset();
  // Loads a workspace file; what could be built replaces the network even
  // when there are problems (they are returned and logged). A file that
  // cannot be read at all leaves everything as it was and returns its problem.
  std::vector<Problem> open(const std::filesystem::path& file);
  // Builds the network from workspace text (an autosave) as an unsaved,
  // untitled (or `origin`-titled) document.
  std::vector<Problem> restore(const std::string& text, const std::filesystem::path& origin);
  // Atomic (saveWorkspace). Throws std::runtime_error.
  void save(const std::filesystem::path& file);

  void markChanged();
  bool hasPendingChange() const { return pending_; }
  double secondsSinceChange() const;
  // Records an undo step when the network differs from the last recorded
  // state. Returns whether one was recorded.
  bool commit();
  bool canUndo() const { return undo_.canUndo() || pending_; }
  bool canRedo() const { return undo_.canRedo(); }
  // Returns false when there was nothing to undo/redo.
  bool undo();
  bool redo();
  std::size_t undoSteps() const { return undo_.index(); }

  // The workspace as JSON text with absolute paths (undo states, autosave).
  std::string snapshot() const;

  // The workspace's animation section (the timeline edits it). Setting it
  // is a change like any other: undone, marked unsaved, saved.
  const std::optional<animation::Animation>& animation() const { return animation_; }
  void setAnimation(std::optional<animation::Animation> animation);

 private:
  void adopt(std::unique_ptr<Network> network);
  void restoreState(const std::string& state);

  const ProcessorRegistry& registry_;
  Log& log_;
  std::unique_ptr<Network> network_;
  // The workspace's animation section: saved, part of every undo state.
  std::optional<animation::Animation> animation_;
  unsigned generation_ = 0;
  std::vector<std::string> editedPath_;
  std::filesystem::path path_;
  UndoStack undo_;
  // The saved state as comparableState() gives it; empty: nothing saved matches.
  std::string comparableState() const;
  void refreshDirty();
  std::string savedState_;
  bool dirty_ = false;
  double lastRefresh_ = 0.0;
  bool pending_ = false;
  double lastChange_ = 0.0;
};

// Gives every processor without a position in editorData() one, in layers
// by distance from the sources, so hand-written workspaces look tidy.
void placeUnplacedProcessors(Network& network);

}  // namespace voxflow::editor
