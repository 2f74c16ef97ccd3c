#include "shortcuts.h"

#include <imgui.h>

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>

namespace voxflow::editor {

const std::vector<Shortcut>& shortcutTable() {
  // The first entry of a command is the one its menu shows.
  static const std::vector<Shortcut> table{
      {Command::New, "Ctrl+N", GLFW_KEY_N, true},
      {Command::Open, "Ctrl+O", GLFW_KEY_O, true},
      {Command::Save, "Ctrl+S", GLFW_KEY_S, true},
      {Command::SaveAs, "Ctrl+Shift+S", GLFW_KEY_S, true, true},
      {Command::Quit, "Ctrl+Q", GLFW_KEY_Q, true},
      {Command::Undo, "Ctrl+Z", GLFW_KEY_Z, true},
      {Command::Redo, "Ctrl+Shift+Z", GLFW_KEY_Z, true, true},
      {Command::Redo, "Ctrl+Y", GLFW_KEY_Y, true},
      {Command::SelectAll, "Ctrl+A", GLFW_KEY_A, true},
      {Command::Group, "Ctrl+G", GLFW_KEY_G, true},
      {Command::Delete, "Del", GLFW_KEY_DELETE, false, false, true},
      {Command::Delete, "Backspace", GLFW_KEY_BACKSPACE, false, false, true},
      {Command::FrameAll, "F", GLFW_KEY_F, false, false, true},
      {Command::Screenshot, "F12", GLFW_KEY_F12},
  };
  return table;
}

const char* keysOf(Command command) {
  for (const auto& s : shortcutTable())
    if (s.command == command) return s.keys;
  return nullptr;
}

std::optional<Shortcut> findShortcut(std::string_view keys) {
  auto lower = [](std::string_view t) {
    std::string s(t);
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  const std::string wanted = lower(keys) == "delete" ? "del" : lower(keys);
  for (const auto& s : shortcutTable())
    if (lower(s.keys) == wanted) return s;
  return std::nullopt;
}

bool pressed(const Shortcut& s) {
  const ImGuiIO& io = ImGui::GetIO();
  // Exact modifiers: Ctrl+Z must not fire for Ctrl+Shift+Z.
  return io.KeyCtrl == s.ctrl && io.KeyShift == s.shift && !io.KeyAlt && ImGui::IsKeyPressed(s.key, false);
}

}  // namespace voxflow::editor
