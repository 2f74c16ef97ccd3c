#include "transfer_function_editor.h"

#include <imgui.h>

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "imgui_glm.h"
#include "ui_targets.h"
#include "voxflow/graph/processor.h"

namespace voxflow::editor {
namespace {

// The index of the key equal to `key` after sorting, or -1.
int indexOf(const TransferFunction& tf, const TransferKey& key) {
  const auto& keys = tf.keys();
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == key) return static_cast<int>(i);
  return -1;
}

}  // namespace

bool TransferFunctionEditor::draw(TransferFunctionProperty& prop, const std::vector<float>& histogram) {
  const std::string key = (prop.owner() ? prop.owner()->id() : std::string()) + "." + prop.id();
  if (key != propertyKey_) {
    propertyKey_ = key;
    selected_ = dragging_ = -1;
  }
  bool changed = false;
  TransferFunction tf = prop.get();
  std::vector<TransferKey> keys = tf.keys();
  if (selected_ >= static_cast<int>(keys.size())) selected_ = -1;

  const float width = std::max(ImGui::GetContentRegionAvail().x, 120.0f);
  const glm::vec2 size(width, 130.0f);
  const glm::vec2 p0 = gv(ImGui::GetCursorScreenPos());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImGui::InvisibleButton("tf_area", iv(size), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered();
  uiTargets().record("tf:" + key, {p0, p0 + size});
  dl->AddRectFilled(iv(p0), iv(p0 + size), IM_COL32(22, 22, 26, 255));

  // Histogram, log-scaled so that a huge background bin does not flatten the rest.
  if (!histogram.empty()) {
    float maxLog = 0.0f;
    for (float c : histogram) maxLog = std::max(maxLog, std::log1p(c));
    const float bw = size.x / histogram.size();
    for (std::size_t i = 0; i < histogram.size(); ++i) {
      const float h = maxLog > 0 ? std::log1p(histogram[i]) / maxLog : 0.0f;
      dl->AddRectFilled(iv(p0 + glm::vec2(i * bw, size.y * (1.0f - h))), iv(p0 + glm::vec2((i + 1) * bw, size.y)),
                        IM_COL32(90, 90, 100, 160));
    }
  } else {
    dl->AddText(iv(p0 + glm::vec2(6, 6)), IM_COL32(120, 120, 130, 255), "no volume input: no histogram");
  }

  // The processor's mark on the data (the automatic opacity's threshold):
  // a line across the histogram at its value, with what it is.
  if (const auto mark = prop.mark()) {
    const float x = p0.x + std::clamp(*mark, 0.0f, 1.0f) * size.x;
    constexpr ImU32 kMark = IM_COL32(255, 170, 60, 255);
    for (float y = p0.y; y < p0.y + size.y; y += 8.0f)
      dl->AddLine(ImVec2(x, y), ImVec2(x, std::min(y + 5.0f, p0.y + size.y)), kMark, 2.0f);
    char text[96];
    std::snprintf(text, sizeof text, "%s %.3f", prop.markLabel().c_str(), *mark);
    const float w = ImGui::CalcTextSize(text).x;
    // Beside the line, on the side with room.
    const float tx = x + 4.0f + w <= p0.x + size.x ? x + 4.0f : std::max(p0.x + 2.0f, x - 4.0f - w);
    dl->AddText(ImVec2(tx, p0.y + 3.0f), kMark, text);
    uiTargets().record("tf-mark:" + key, {glm::vec2(x - 1.0f, p0.y), glm::vec2(x + 1.0f, p0.y + size.y)});
  }

  auto toScreen = [&](float pos, float alpha) { return p0 + glm::vec2(pos * size.x, (1.0f - alpha) * size.y); };
  // The opacity curve, coloured by the function.
  constexpr int kSteps = 96;
  for (int i = 0; i < kSteps; ++i) {
    const float a = i / float(kSteps), b = (i + 1) / float(kSteps);
    const glm::vec4 ca = tf.evaluate(a), cb = tf.evaluate(b);
    dl->AddLine(iv(toScreen(a, std::clamp(ca.a, 0.0f, 1.0f))), iv(toScreen(b, std::clamp(cb.a, 0.0f, 1.0f))),
                rgba(glm::vec3(glm::mix(glm::vec3(ca), glm::vec3(1.0f), 0.3f))), 2.0f);
  }
  const glm::vec2 mouse = gv(ImGui::GetIO().MousePos);
  int hoveredKey = -1;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const glm::vec2 c = toScreen(keys[i].position, std::clamp(keys[i].color.a, 0.0f, 1.0f));
    if (glm::length(mouse - c) < 7.0f) hoveredKey = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const glm::vec2 c = toScreen(keys[i].position, std::clamp(keys[i].color.a, 0.0f, 1.0f));
    const bool sel = static_cast<int>(i) == selected_;
    dl->AddCircleFilled(iv(c), sel ? 7.0f : 5.5f, rgba(glm::vec3(keys[i].color)));
    dl->AddCircle(iv(c), sel ? 7.0f : 5.5f,
                  sel ? IM_COL32(255, 230, 120, 255) : (static_cast<int>(i) == hoveredKey ? IM_COL32_WHITE
                                                                                          : IM_COL32(0, 0, 0, 255)),
                  0, 2.0f);
  }
  dl->AddRect(iv(p0), iv(p0 + size), IM_COL32(80, 80, 90, 255));

  // Colour ramp under the graph (colour only, and with opacity over black).
  const glm::vec2 r0 = p0 + glm::vec2(0, size.y + 2);
  for (int i = 0; i < kSteps; ++i) {
    const float a = i / float(kSteps), b = (i + 1) / float(kSteps);
    const glm::vec4 c = tf.evaluate((a + b) * 0.5f);
    dl->AddRectFilled(iv(r0 + glm::vec2(a * size.x, 0)), iv(r0 + glm::vec2(b * size.x, 8)), rgba(glm::vec3(c)));
    dl->AddRectFilled(iv(r0 + glm::vec2(a * size.x, 8)), iv(r0 + glm::vec2(b * size.x, 16)),
                      rgba(glm::vec3(c) * std::clamp(c.a, 0.0f, 1.0f)));
  }
  ImGui::Dummy(ImVec2(size.x, 18));

  // Interaction.
  const glm::vec2 rel = glm::clamp((mouse - p0) / size, glm::vec2(0.0f), glm::vec2(1.0f));
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (hoveredKey >= 0) {
      selected_ = dragging_ = hoveredKey;
    } else {
      TransferKey k{rel.x, tf.evaluate(rel.x)};
      k.color.a = 1.0f - rel.y;
      tf.addKey(k);
      selected_ = dragging_ = indexOf(tf, k);
      changed = true;
    }
  }
  if (dragging_ >= 0 && dragging_ < static_cast<int>(tf.keys().size()) && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
      !changed && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 1.0f)) {
    std::vector<TransferKey> ks = tf.keys();
    ks[dragging_].position = rel.x;
    ks[dragging_].color.a = 1.0f - rel.y;
    const TransferKey moved = ks[dragging_];
    tf = TransferFunction(ks);
    selected_ = dragging_ = indexOf(tf, moved);
    changed = true;
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) dragging_ = -1;
  const bool deleteKey = selected_ >= 0 && ImGui::IsWindowFocused() && !ImGui::GetIO().WantTextInput &&
                         ImGui::IsKeyPressed(GLFW_KEY_DELETE);
  if ((hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && hoveredKey >= 0) || deleteKey) {
    const int victim = deleteKey ? selected_ : hoveredKey;
    if (tf.keys().size() > 1) {
      tf.removeKey(victim);
      selected_ = dragging_ = -1;
      changed = true;
    }
  }
  if (hovered && hoveredKey >= 0 && dragging_ < 0) {
    const auto& k = tf.keys()[hoveredKey];
    ImGui::SetTooltip("value %.3f, opacity %.3f\ndrag to move, right-click to delete", k.position, k.color.a);
  } else if (hovered && dragging_ < 0) {
    ImGui::SetTooltip("value %.3f: click to add a key", rel.x);
  }

  // The selected key's colour and numbers.
  if (selected_ >= 0 && selected_ < static_cast<int>(tf.keys().size())) {
    TransferKey k = tf.keys()[selected_];
    float pos = k.position;
    ImGui::SetNextItemWidth(std::max(60.0f, width * 0.3f));
    bool edited = ImGui::DragFloat("value##key", &pos, 0.002f, 0.0f, 1.0f, "%.3f");
    ImGui::SameLine();
    glm::vec4 c = k.color;
    edited |= ImGui::ColorEdit4("colour##key", &c.r, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_AlphaBar);
    ImGui::SameLine();
    if (ImGui::SmallButton("delete key") && tf.keys().size() > 1) {
      tf.removeKey(selected_);
      selected_ = -1;
      changed = true;
    } else if (edited) {
      std::vector<TransferKey> ks = tf.keys();
      ks[selected_] = {std::clamp(pos, 0.0f, 1.0f), glm::clamp(c, 0.0f, 1.0f)};
      const TransferKey moved = ks[selected_];
      tf = TransferFunction(ks);
      selected_ = indexOf(tf, moved);
      changed = true;
    }
  } else {
    ImGui::TextDisabled("%zu keys; click a key to edit its colour", tf.keys().size());
  }
  ImGui::SetNextItemWidth(std::max(80.0f, width * 0.5f));
  if (ImGui::BeginCombo("preset", "apply a preset...")) {
    for (const auto& name : TransferFunction::presetNames())
      if (ImGui::Selectable(name.c_str())) {
        tf = TransferFunction::preset(name);
        selected_ = -1;
        changed = true;
      }
    ImGui::EndCombo();
  }
  if (changed) prop.set(tf);
  return changed;
}

}  // namespace voxflow::editor
