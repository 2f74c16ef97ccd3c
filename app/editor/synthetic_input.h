#pragma once
// Mouse and key input played into Dear ImGui frame by frame, as if a user
// did it: what scripts use (`ui-connect`, `ui-drag`, `ui-key`, ...) to drive
// the real widgets (the network view's drag-to-connect, a canvas drag, the
// keyboard shortcuts) and not only the functions behind them. Applied after
// the GLFW backend has read the real devices and before ImGui::NewFrame.
#include <deque>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow::editor {

struct InputFrame {
  glm::vec2 mouse{0.0f};
  bool buttons[3] = {false, false, false};  // left, right, middle
  float wheel = 0.0f;
  bool ctrl = false, shift = false;
  int key = -1;  // a GLFW key held down during this frame
};

class SyntheticInput {
 public:
  bool pending() const { return !frames_.empty(); }
  void clear() { frames_.clear(); }
  void add(const InputFrame& f) { frames_.push_back(f); }
  // Move there, press, move in `steps` frames to `to` holding the button, release.
  void drag(glm::vec2 from, glm::vec2 to, int button = 0, bool ctrl = false, bool shift = false, int steps = 8);
  void click(glm::vec2 at, int button = 0, bool doubleClick = false);
  void key(int glfwKey, bool ctrl, bool shift);
  // Call between ImGui_ImplGlfw_NewFrame and ImGui::NewFrame.
  void apply();

 private:
  std::deque<InputFrame> frames_;
  int heldKey_ = -1;
};

}  // namespace voxflow::editor
