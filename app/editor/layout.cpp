#include "layout.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "imgui_glm.h"
#include "ui_targets.h"

namespace voxflow::editor {
namespace {

constexpr float kSplitter = 6.0f;     // the grab width of a splitter
constexpr float kMinNetwork = 160.0f;  // what the network keeps at least

float sizeFrom(const nlohmann::json& layout, const char* key, float fallback) {
  auto it = layout.find(key);
  if (it == layout.end() || !it->is_number()) return fallback;
  const float v = it->get<float>();
  return std::isfinite(v) && v >= 0.0f ? v : fallback;
}

}  // namespace

void Layout::fromJson(const nlohmann::json& editorData) {
  if (dragging_) return;  // the drag under way owns the sizes until it ends
  static const nlohmann::json kNone = nlohmann::json::object();
  auto it = editorData.find("layout");
  const nlohmann::json& l = it != editorData.end() && it->is_object() ? *it : kNone;
  processors_ = sizeFrom(l, "processors", kProcessors);
  canvases_ = sizeFrom(l, "canvases", -1.0f);
  properties_ = sizeFrom(l, "properties", kProperties);
  bottom_ = sizeFrom(l, "bottom", kBottom);
}

void Layout::toJson(nlohmann::json& editorData) const {
  auto px = [](float v) { return static_cast<int>(std::lround(v)); };  // whole pixels in the file
  nlohmann::json l = {{"processors", px(processors_)}, {"properties", px(properties_)}, {"bottom", px(bottom_)}};
  if (canvases_ >= 0.0f) l["canvases"] = px(canvases_);
  editorData["layout"] = std::move(l);
}

bool Layout::set(const std::string& name, float value) {
  if (!std::isfinite(value) || value < 0.0f) return false;
  if (name == "processors") processors_ = value;
  else if (name == "canvases") canvases_ = value;
  else if (name == "properties") properties_ = value;
  else if (name == "bottom") bottom_ = value;
  else return false;
  return true;
}

float Layout::get(const std::string& name) const {
  if (name == "processors") return processors_;
  if (name == "canvases") return canvases_;
  if (name == "properties") return properties_;
  if (name == "bottom") return bottom_;
  return -1.0f;
}

Layout::Regions Layout::regions(glm::vec2 origin, glm::vec2 size, bool withCanvases) const {
  // Each size within what the window allows, the network keeping its minimum.
  const float bottom = std::clamp(bottom_, 60.0f, std::max(60.0f, size.y * 0.7f));
  const float middle = std::max(1.0f, size.y - bottom);
  const float left = std::clamp(processors_, 120.0f, std::max(120.0f, size.x * 0.35f));
  const float right = std::clamp(properties_, 220.0f, std::max(220.0f, size.x - left - kMinNetwork));
  const float rest = std::max(0.0f, size.x - left - right);
  float canvases = 0.0f;
  if (withCanvases)
    canvases = std::clamp(canvases_ < 0.0f ? rest * 0.45f : canvases_, std::min(120.0f, rest),
                          std::max(0.0f, rest - kMinNetwork));
  Regions r;
  r.processors = {origin, {left, middle}};
  r.network = {origin + glm::vec2(left, 0.0f), {std::max(1.0f, rest - canvases), middle}};
  r.canvases = {origin + glm::vec2(left + rest - canvases, 0.0f), {canvases, middle}};
  r.properties = {origin + glm::vec2(size.x - right, 0.0f), {right, middle}};
  r.bottom = {origin + glm::vec2(0.0f, middle), {size.x, bottom}};
  return r;
}

bool Layout::drawSplitters(const Regions& r) {
  struct Bar {
    const char* name;
    glm::vec2 min, size;
    bool vertical;  // a vertical bar moves left and right
    float* value;
    float sign;  // how the value follows the mouse
  };
  const bool canvases = r.canvases.size.x > 0.0f;
  Bar bars[] = {
      {"processors", {r.network.min.x - kSplitter * 0.5f, r.network.min.y}, {kSplitter, r.network.size.y}, true,
       &processors_, 1.0f},
      {"canvases", {r.canvases.min.x - kSplitter * 0.5f, r.canvases.min.y}, {kSplitter, r.canvases.size.y}, true,
       &canvases_, -1.0f},
      {"properties", {r.properties.min.x - kSplitter * 0.5f, r.properties.min.y}, {kSplitter, r.properties.size.y},
       true, &properties_, -1.0f},
      {"bottom", {r.bottom.min.x, r.bottom.min.y - kSplitter * 0.5f}, {r.bottom.size.x, kSplitter}, false, &bottom_,
       -1.0f},
  };
  bool anyActive = false, ended = false;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  for (Bar& b : bars) {
    if (!canvases && b.value == &canvases_) continue;
    ImGui::SetNextWindowPos(iv(b.min));
    ImGui::SetNextWindowSize(iv(b.size));
    const std::string window = std::string("##splitter_") + b.name;
    ImGui::Begin(window.c_str(), nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoFocusOnAppearing |
                     ImGuiWindowFlags_NoScrollWithMouse);
    ImGui::InvisibleButton("bar", iv(b.size));
    uiTargets().recordLastItem(std::string("splitter:") + b.name);
    const bool active = ImGui::IsItemActive();
    if (active || ImGui::IsItemHovered()) {
      ImGui::SetMouseCursor(b.vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
      ImGui::GetWindowDrawList()->AddRectFilled(iv(b.min), iv(b.min + b.size), IM_COL32(90, 140, 220, 160));
    }
    if (active) {
      anyActive = true;
      if (*b.value < 0.0f) *b.value = r.canvases.size.x;  // the automatic width becomes the user's
      const ImVec2 d = ImGui::GetIO().MouseDelta;
      const float delta = (b.vertical ? d.x : d.y) * b.sign;
      if (delta != 0.0f) {
        // Start from what is shown (the asked size may be clamped), never below 0.
        const float shown = b.value == &processors_   ? r.processors.size.x
                            : b.value == &canvases_   ? r.canvases.size.x
                            : b.value == &properties_ ? r.properties.size.x
                                                      : r.bottom.size.y;
        *b.value = std::max(0.0f, shown + delta);
        changed_ = true;
      }
    }
    ImGui::End();
  }
  ImGui::PopStyleVar(3);
  if (dragging_ && !anyActive) {
    ended = changed_;
    changed_ = false;
  }
  dragging_ = anyActive;
  return ended;
}

}  // namespace voxflow::editor
