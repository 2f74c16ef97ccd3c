#include "processor_list.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <map>

#include "ui_targets.h"

namespace voxflow::editor {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

bool ProcessorList::matches(const RegisteredProcessor& entry, const std::string& search) {
  if (search.empty()) return true;
  const std::string needle = lower(search);
  for (const std::string* field : {&entry.info->type, &entry.info->displayName, &entry.info->category,
                                   &entry.info->description, &entry.origin})
    if (lower(*field).find(needle) != std::string::npos) return true;
  return false;
}

void ProcessorList::draw() {
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputTextWithHint("##search", "search name, category, description", &search_);
  std::map<std::string, std::vector<const RegisteredProcessor*>> byCategory;
  int shown = 0;
  for (auto* r : registry_.all())
    if (matches(*r, search_)) {
      byCategory[r->info->category.empty() ? "Other" : r->info->category].push_back(r);
      ++shown;
    }
  ImGui::BeginChild("processor_entries");
  if (shown == 0) ImGui::TextDisabled("no processor matches '%s'", search_.c_str());
  for (auto& [category, entries] : byCategory) {
    ImGui::SetNextItemOpen(true, search_.empty() ? ImGuiCond_Once : ImGuiCond_Always);
    if (!ImGui::TreeNodeEx(category.c_str(), ImGuiTreeNodeFlags_SpanAvailWidth)) continue;
    for (auto* r : entries) {
      ImGui::PushID(r->info->type.c_str());
      ImGui::Selectable(r->info->displayName.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick);
      uiTargets().recordLastItem("processor:" + r->info->type);
      if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
        try {
          selection_.set(actions_.addProcessor(r->info->type, {}, view_.suggestPosition()).id());
        } catch (const std::exception& e) {
          log_.error(e.what());
        } catch (...) {  // a plugin's constructor is foreign code
          log_.error("adding " + r->info->type + " failed with an exception that is not a std::exception");
        }
      }
      if (ImGui::BeginDragDropSource()) {
        ImGui::SetDragDropPayload(kProcessorPayload, r->info->type.data(), r->info->type.size());
        ImGui::Text("add %s", r->info->displayName.c_str());
        ImGui::EndDragDropSource();
      } else if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::Text("%s (type %s)", r->info->displayName.c_str(), r->info->type.c_str());
        ImGui::PushTextWrapPos(380.0f);
        ImGui::TextUnformatted(r->info->description.c_str());
        ImGui::PopTextWrapPos();
        ImGui::TextDisabled("module: %s%s", r->origin.c_str(), r->info->isSink ? "  (sink)" : "");
        ImGui::TextDisabled("double-click to add, or drag onto the network");
        ImGui::EndTooltip();
      }
      ImGui::PopID();
    }
    ImGui::TreePop();
  }
  ImGui::EndChild();
}

}  // namespace voxflow::editor
