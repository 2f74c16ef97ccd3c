#pragma once
// What the editor keeps between sessions, in its state folder
// ($VOXFLOW_EDITOR_STATE_DIR, else $XDG_STATE_HOME/voxflow-editor, else
// ~/.local/state/voxflow-editor):
//
//   recent.json           the recently opened workspaces, newest first
//   autosave-<pid>.json   the unsaved network of a running editor, written
//                         every 30 s while it has unsaved changes and removed
//                         when it exits normally. A file whose process is
//                         gone is what a crash left: the next editor offers it.
//   autosave-<pid>.origin the workspace file it was a change of (may be empty)
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace voxflow::editor {

class EditorState {
 public:
  EditorState();
  const std::filesystem::path& folder() const { return folder_; }

  const std::vector<std::filesystem::path>& recent() const { return recent_; }
  void addRecent(const std::filesystem::path& file);

  // Writes this process's autosave file (atomically). Errors are returned.
  std::optional<std::string> autosave(const std::string& workspaceText, const std::filesystem::path& origin);
  // Removes this process's autosave (normal exit, or work saved).
  void removeAutosave();

  struct Orphan {
    std::filesystem::path file;    // the autosave-<pid>.json
    std::filesystem::path origin;  // what it was a change of (may be empty)
    std::string text;
  };
  // Autosaves left by editors that are no longer running.
  std::vector<Orphan> orphanedAutosaves() const;
  static void discard(const Orphan& orphan);

 private:
  void saveRecent() const;
  std::filesystem::path ownAutosave() const;

  std::filesystem::path folder_;
  std::vector<std::filesystem::path> recent_;
};

}  // namespace voxflow::editor
