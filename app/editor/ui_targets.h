#pragma once
// Where named widgets were drawn in the last frame ("menu:Save as...",
// "processor:RayCaster", "dialog:Open", "file:mip.json",
// "tf:raycaster.transfer_function", "option:Maximum intensity projection"),
// so that scripts can play mouse input onto them (ui-click-item, ui-drop,
// ui-tf-click) exactly as a user would point at them. View state only.
#include <map>
#include <optional>
#include <string>

#include <glm/glm.hpp>

namespace voxflow::editor {

struct UiRect {
  glm::vec2 min{0.0f}, max{0.0f};
  glm::vec2 centre() const { return (min + max) * 0.5f; }
};

class UiTargets {
 public:
  // Records the last ImGui item under `name` for this frame.
  void recordLastItem(const std::string& name);
  void record(const std::string& name, UiRect rect) { current_[name] = rect; }
  // Call at the start of each frame: what was drawn last frame becomes findable.
  void newFrame();
  std::optional<UiRect> find(const std::string& name) const;
  // What this frame drew so far (the whole frame once it is drawn).
  const std::map<std::string, UiRect>& current() const { return current_; }

 private:
  std::map<std::string, UiRect> current_, last_;
};

// The editor's one registry (owned by the process, used by the panels).
UiTargets& uiTargets();

}  // namespace voxflow::editor
