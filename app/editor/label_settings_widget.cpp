#include "label_settings_widget.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "ui_targets.h"

namespace voxflow::editor {
namespace {

// More rows than this scroll inside the table (a brain parcellation has
// hundreds), so the properties after it stay within reach.
constexpr int kMaxVisibleRows = 14;

const ImVec4 kWarning(1.0f, 0.62f, 0.15f, 1.0f);

bool namesAny(const LabelOverride& entry, const LabelTable& labels) {
  return std::any_of(labels.labels().begin(), labels.labels().end(), [&](const Label& l) { return entry.names(l); });
}

}  // namespace

bool LabelSettingsWidget::draw(LabelSettingsProperty& property, const std::string& path, bool hasInput) {
  const std::shared_ptr<const LabelTable> labels = hasInput ? property.available() : nullptr;
  const LabelSettings& settings = property.get();
  // This frame's edits, made one after another (Show all changes every row).
  LabelSettings next = settings;
  bool edited = false;
  auto edit = [&](const Label& label, const std::function<void(LabelOverride&)>& change) {
    next = next.edited(label, change);
    edited = true;
  };

  const bool any = labels && !labels->empty();
  ImGui::BeginDisabled(!any);
  const bool showAll = ImGui::SmallButton("Show all");
  uiTargets().recordLastItem("label-show-all:" + path);
  ImGui::SameLine();
  const bool hideAll = ImGui::SmallButton("Hide all");
  uiTargets().recordLastItem("label-hide-all:" + path);
  ImGui::EndDisabled();
  if (any && (showAll || hideAll))
    for (const Label& l : labels->labels()) edit(l, [&](LabelOverride& o) { o.visible = showAll; });

  if (!labels) {
    // Not yet run on a label map: say why the list is empty, and what the
    // settings hold meanwhile (they apply once the labels arrive).
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled(hasInput ? "The labels are listed once the processor has run on a label map."
                                 : "No label map yet: connect one to the processor's input to list its labels here.");
    if (!settings.empty()) ImGui::TextDisabled("Changes to the table: %s", settings.toJson().dump().c_str());
    ImGui::PopTextWrapPos();
  } else if (labels->empty()) {
    ImGui::TextDisabled("The label map holds no labels (background only).");
  } else {
    const int rows = static_cast<int>(labels->size());
    const bool scroll = rows > kMaxVisibleRows;
    const float rowHeight = ImGui::GetFrameHeight() + ImGui::GetStyle().CellPadding.y * 2.0f;
    const ImVec2 outer(0.0f, scroll ? rowHeight * static_cast<float>(kMaxVisibleRows + 1) : 0.0f);
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersOuter | ImGuiTableFlags_BordersInnerH |
                                  ImGuiTableFlags_SizingFixedFit | (scroll ? ImGuiTableFlags_ScrollY : 0);
    if (ImGui::BeginTable("labels", 4, flags, outer)) {
      const float width = ImGui::GetContentRegionAvail().x;
      // Every fixed column has its width from the first frame: one left to
      // fit its contents moves the others a frame later, under the pointer.
      ImGui::TableSetupScrollFreeze(0, 1);
      ImGui::TableSetupColumn("##colour", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFrameHeight());
      ImGui::TableSetupColumn("Label", ImGuiTableColumnFlags_WidthStretch);
      ImGui::TableSetupColumn("Shown", ImGuiTableColumnFlags_WidthFixed,
                              std::max(ImGui::CalcTextSize("Shown").x, ImGui::GetFrameHeight()));
      ImGui::TableSetupColumn("Opacity", ImGuiTableColumnFlags_WidthFixed, std::max(60.0f, width * 0.3f));
      ImGui::TableHeadersRow();
      ImGuiListClipper clipper;
      clipper.Begin(rows);
      while (clipper.Step()) {
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
          const Label& l = labels->labels()[static_cast<std::size_t>(i)];
          const LabelOverride* o = settings.find(l);
          glm::vec3 color = o && o->color ? *o->color : glm::vec3(l.color);
          bool visible = o && o->visible ? *o->visible : l.visible;
          float opacity = o && o->opacity ? *o->opacity : 1.0f;
          const bool highlighted = o && o->highlight.value_or(false);
          // A label map of several layers may use one value in each layer.
          const std::string at =
              path + ":" + std::to_string(l.value) + (l.layer != 0 ? "@" + std::to_string(l.layer) : std::string());
          ImGui::PushID(at.c_str());
          ImGui::TableNextRow();

          ImGui::TableSetColumnIndex(0);
          if (ImGui::ColorEdit3("##colour", &color.x, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_NoLabel))
            edit(l, [&](LabelOverride& e) { e.color = color; });
          uiTargets().recordLastItem("label-color:" + at);

          ImGui::TableSetColumnIndex(1);
          // Bright where the settings change the label, as a changed
          // property's name; dim while it is hidden.
          const ImU32 text = !visible ? IM_COL32(120, 124, 132, 255)
                             : o      ? IM_COL32(255, 255, 255, 255)
                                      : IM_COL32(190, 195, 205, 255);
          ImGui::PushStyleColor(ImGuiCol_Text, text);
          ImGui::AlignTextToFramePadding();
          const ImVec2 nameSize(ImGui::CalcTextSize(l.name.c_str()).x, 0.0f);
          if (ImGui::Selectable(l.name.c_str(), highlighted, ImGuiSelectableFlags_AllowItemOverlap, nameSize))
            edit(l, [&](LabelOverride& e) { e.highlight = !highlighted; });
          ImGui::PopStyleColor();
          uiTargets().recordLastItem("label-name:" + at);
          if (ImGui::IsItemHovered()) {
            ImGui::BeginTooltip();
            if (l.layer != 0) ImGui::Text("%s: value %u in layer %d", l.name.c_str(), l.value, l.layer);
            else ImGui::Text("%s: value %u", l.name.c_str(), l.value);
            if (!l.terminology.empty()) ImGui::TextDisabled("%s", l.terminology.c_str());
            if (o) ImGui::TextDisabled("changed: %s", LabelSettings(std::vector<LabelOverride>{*o}).toJson()[0].dump().c_str());
            ImGui::TextDisabled("click: %s; right-click: back to the table", highlighted ? "stop highlighting" : "highlight (the others fade)");
            ImGui::EndTooltip();
          }
          if (ImGui::BeginPopupContextItem("label_menu")) {
            if (ImGui::MenuItem("Back to the table (colour, shown, opacity 1)", nullptr, false, o != nullptr))
              edit(l, [](LabelOverride& e) {
                LabelOverride table;  // changes nothing: the entry goes
                table.label = e.label;
                table.layer = e.layer;
                e = table;
              });
            ImGui::EndPopup();
          }
          ImGui::SameLine();
          if (l.layer != 0) ImGui::TextDisabled("%u, layer %d", l.value, l.layer);
          else ImGui::TextDisabled("%u", l.value);

          ImGui::TableSetColumnIndex(2);
          if (ImGui::Checkbox("##visible", &visible)) edit(l, [&](LabelOverride& e) { e.visible = visible; });
          uiTargets().recordLastItem("label-visible:" + at);

          ImGui::TableSetColumnIndex(3);
          ImGui::SetNextItemWidth(-1.0f);
          if (ImGui::SliderFloat("##opacity", &opacity, 0.0f, 1.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp))
            edit(l, [&](LabelOverride& e) { e.opacity = opacity; });
          uiTargets().recordLastItem("label-opacity:" + at);
          ImGui::PopID();
        }
      }
      ImGui::EndTable();
    }
    // Entries about no label of this volume make the processor refuse the
    // settings: show them where they can be removed.
    for (const LabelOverride& e : settings.entries()) {
      if (namesAny(e, *labels)) continue;
      ImGui::PushID(e.labelText().c_str());
      ImGui::AlignTextToFramePadding();
      ImGui::TextColored(kWarning, "The volume has no label %s", e.labelText().c_str());
      ImGui::SameLine();
      if (ImGui::SmallButton("Remove")) {
        std::vector<LabelOverride> kept;
        for (const LabelOverride& k : next.entries())
          if (!(k.label == e.label)) kept.push_back(k);
        next = LabelSettings(std::move(kept));
        edited = true;
      }
      ImGui::PopID();
    }
  }
  if (edited && !(next == settings)) {
    property.set(std::move(next));
    return true;
  }
  return false;
}

}  // namespace voxflow::editor
