#pragma once
// What the editor keeps between sessions, in its state folder
// ($VOXFLOW_EDITOR_STATE_DIR, else $XDG_STATE_HOME/voxflow-editor, else
// ~/.local/state/voxflow-editor):
//
//   recent.json           the recently opened workspaces, newest first
//   autosave-<id>.json    the unsaved network of a running editor, written
//                         every 30 s while it has unsaved changes and removed
//                         when it exits normally (<id>: pid and start time,
//                         unique even when a pid is reused)
//   autosave-<id>.origin  the workspace file it was a change of (may be empty)
//   autosave-<id>.lock    locked (flock) by its editor for as long as it runs.
//                         The kernel drops the lock when the process ends, however
//                         it ends, so an autosave whose lock can be taken is what
//                         a crash left: the next editor claims it (holds the lock)
//                         and offers it. A pid test (kill(pid, 0)) was fooled
//                         by any process that got the crashed editor's pid.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace voxflow::editor {

class EditorState {
 public:
  EditorState();
  ~EditorState();
  EditorState(const EditorState&) = delete;
  EditorState& operator=(const EditorState&) = delete;
  const std::filesystem::path& folder() const { return folder_; }

  const std::vector<std::filesystem::path>& recent() const { return recent_; }
  void addRecent(const std::filesystem::path& file);

  // Writes this process's autosave file (atomically). Errors are returned.
  std::optional<std::string> autosave(const std::string& workspaceText, const std::filesystem::path& origin);
  // Removes this process's autosave (normal exit, or work saved).
  void removeAutosave();

  struct Orphan {
    std::filesystem::path file;    // the autosave-<id>.json
    std::filesystem::path origin;  // what it was a change of (may be empty)
    // The text is read only when it is restored (readOrphan): listing a
    // folder of large autosaves must not hold them all in memory at once.
    // Holds its lock while any copy lives, so that two editors started at
    // once do not both offer it.
    std::shared_ptr<const int> claim;
  };
  // Autosaves left by editors that are no longer running (their lock is free).
  std::vector<Orphan> orphanedAutosaves() const;
  static void discard(const Orphan& orphan);
  // The autosave's workspace text. Throws std::runtime_error naming the
  // file when it cannot be read or is not a Voxflow workspace (a crash
  // while writing, a damaged disk): such an autosave is never restored as an
  // empty network, and never deleted, since it may be all that is left.
  static std::string readOrphan(const Orphan& orphan);

 private:
  void saveRecent() const;
  std::filesystem::path ownAutosave() const;

  std::filesystem::path folder_;
  std::vector<std::filesystem::path> recent_;
  std::string id_;   // <pid>-<start time>
  int lock_ = -1;    // autosave-<id>.lock, locked while this editor runs
};

}  // namespace voxflow::editor
