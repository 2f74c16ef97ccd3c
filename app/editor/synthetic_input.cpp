#include "synthetic_input.h"

#include <imgui.h>

namespace voxflow::editor {

void SyntheticInput::drag(glm::vec2 from, glm::vec2 to, int button, bool ctrl, bool shift, int steps) {
  InputFrame f;
  f.mouse = from;
  f.ctrl = ctrl;
  f.shift = shift;
  add(f);
  add(f);  // hover first, as a hand does
  f.buttons[button] = true;
  add(f);
  for (int i = 1; i <= steps; ++i) {
    f.mouse = glm::mix(from, to, i / float(steps));
    add(f);
  }
  add(f);  // rest on the target so it is hovered when released
  f.buttons[button] = false;
  for (int i = 0; i < 3; ++i) add(f);
}

void SyntheticInput::click(glm::vec2 at, int button, bool doubleClick) {
  InputFrame f;
  f.mouse = at;
  add(f);
  add(f);
  for (int i = 0; i < (doubleClick ? 2 : 1); ++i) {
    f.buttons[button] = true;
    add(f);
    f.buttons[button] = false;
    add(f);
  }
  // Rest a few frames: what the click opened (a popup, a menu) settles its
  // place before the next step points at it.
  for (int i = 0; i < 3; ++i) add(f);
}

void SyntheticInput::key(int glfwKey, bool ctrl, bool shift) {
  InputFrame f;
  f.mouse = glm::vec2(-1e6f);
  f.ctrl = ctrl;
  f.shift = shift;
  add(f);
  f.key = glfwKey;
  add(f);
  f.key = -1;
  add(f);
}

void SyntheticInput::apply() {
  if (frames_.empty()) return;
  const InputFrame f = frames_.front();
  frames_.pop_front();
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = f.mouse.x < -1e5f ? ImVec2(-FLT_MAX, -FLT_MAX) : ImVec2(f.mouse.x, f.mouse.y);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = f.buttons[b];
  io.MouseWheel = f.wheel;
  io.KeyCtrl = f.ctrl;
  io.KeyShift = f.shift;
  if (heldKey_ >= 0) io.KeysDown[heldKey_] = false;
  heldKey_ = f.key;
  if (f.key >= 0) io.KeysDown[f.key] = true;
}

}  // namespace voxflow::editor
