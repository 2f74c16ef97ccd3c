#include "ui_targets.h"

#include <imgui.h>

namespace voxflow::editor {

void UiTargets::recordLastItem(const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  current_[name] = {{a.x, a.y}, {b.x, b.y}};
}

void UiTargets::newFrame() {
  last_ = std::move(current_);
  current_.clear();
}

std::optional<UiRect> UiTargets::find(const std::string& name) const {
  if (auto it = current_.find(name); it != current_.end()) return it->second;
  if (auto it = last_.find(name); it != last_.end()) return it->second;
  return std::nullopt;
}

UiTargets& uiTargets() {
  static UiTargets targets;
  return targets;
}

}  // namespace voxflow::editor
