#pragma once
// The editor's keyboard shortcuts in one table: what EditorApp binds, what
// the menus show next to their entries, and what the `expect-shortcut`
// script step checks, so a shortcut shown anywhere is a shortcut bound.
// The network view's own keys (Delete, F) act only while it has the focus;
// the others act anywhere except while a text field takes the keys or a
// file dialog is open.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace voxflow::editor {

enum class Command { New, Open, Save, SaveAs, Quit, Undo, Redo, SelectAll, Group, Delete, FrameAll, Screenshot };

struct Shortcut {
  Command command;
  const char* keys;  // as menus and docs write it: "Ctrl+Shift+S"
  int key;           // GLFW_KEY_*
  bool ctrl = false, shift = false;
  bool networkView = false;  // only while the network view has the focus
};

const std::vector<Shortcut>& shortcutTable();
// The text a menu shows for `command` (its first shortcut), or null.
const char* keysOf(Command command);
// Which shortcut "Ctrl+G" (any case, "Del" for Delete) names, if any.
std::optional<Shortcut> findShortcut(std::string_view keys);
// Whether the shortcut's keys were pressed this frame (Dear ImGui's input).
bool pressed(const Shortcut& shortcut);

}  // namespace voxflow::editor
