#include "property_panel.h"

#include <imgui.h>
#include <imgui_internal.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

#include "ui_targets.h"

#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/file_path_property.h"
#include "voxflow/properties/label_settings_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/ports/volume_sequence_port.h"
#include "voxflow/properties/string_property.h"
#include "voxflow/properties/transfer_function_property.h"

namespace voxflow::editor {
namespace {

template <class T>
float minComponent(const T& v) {
  if constexpr (std::is_arithmetic_v<T>) return static_cast<float>(v);
  else {
    float m = static_cast<float>(v[0]);
    for (int i = 1; i < T::length(); ++i) m = std::min(m, static_cast<float>(v[i]));
    return m;
  }
}
template <class T>
float maxComponent(const T& v) {
  if constexpr (std::is_arithmetic_v<T>) return static_cast<float>(v);
  else {
    float m = static_cast<float>(v[0]);
    for (int i = 1; i < T::length(); ++i) m = std::max(m, static_cast<float>(v[i]));
    return m;
  }
}

template <class T, class = void> struct ComponentOf { using type = T; };
template <class T> struct ComponentOf<T, std::void_t<typename T::value_type>> { using type = typename T::value_type; };

// Sliders for ranges a slider can show, drag fields otherwise.
template <class T>
bool numericWidget(NumericProperty<T>& p) {
  T value = p.get();
  // The range the data allows (a time step: the steps there are), else the declared one.
  const float lo = minComponent(p.sliderMin()), hi = maxComponent(p.sliderMax());
  const float range = hi - lo;
  using C = typename ComponentOf<T>::type;
  constexpr bool integral = std::is_integral_v<C>;
  constexpr int n = detail::NumericTraits<T>::components;
  const ImGuiDataType type = integral ? ImGuiDataType_S32 : ImGuiDataType_Float;
  C* data;
  if constexpr (std::is_arithmetic_v<T>) data = &value;
  else data = &value[0];
  const C cmin = static_cast<C>(lo), cmax = static_cast<C>(hi);
  const char* format = integral ? "%d" : (range <= 10.0f ? "%.3f" : "%.2f");
  bool edited;
  if (n == 1 && range <= (integral ? 4096.0f : 1.0e4f)) {
    edited = ImGui::SliderScalar("##value", type, data, &cmin, &cmax, format, ImGuiSliderFlags_AlwaysClamp);
  } else {
    float speed = integral ? std::max(1.0f, range / 2000.0f) : std::max(range / 1000.0f, 1e-4f);
    if (!std::isfinite(speed) || range > 1.0e5f) speed = std::max(0.01f, std::abs(maxComponent(value)) * 0.01f);
    edited = ImGui::DragScalarN("##value", type, data, n, speed, &cmin, &cmax, format, ImGuiSliderFlags_AlwaysClamp);
  }
  if (edited) p.set(value);
  return edited;
}

}  // namespace

std::shared_ptr<const Volume> PropertyPanel::inputVolume(const Processor& p) const {
  for (Inport* in : p.inports()) {
    if (!in->hasData()) continue;
    if (in->dataType() == DataTraits<Volume>::name()) return static_cast<const VolumeInport*>(in)->data();
    if (in->dataType() == DataTraits<VolumeSequence>::name())
      if (auto s = static_cast<const VolumeSequenceInport*>(in)->data(); s && s->size() > 0) return s->step(0);
  }
  return nullptr;
}

bool PropertyPanel::labelText(const std::string& text, float width) {
  // Wrapped by words into the column, two lines at most: the second of a
  // longer name ends in "..." (the tooltip has it whole). Never clipped
  // mid-glyph, never drawn under the widget.
  constexpr int kMaxLines = 2;
  ImFont* font = ImGui::GetFont();
  const float scale = ImGui::GetFontSize() / font->FontSize;
  const char* s = text.c_str();
  const char* end = s + text.size();
  bool cut = false;
  ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(ImGui::GetStyle().ItemSpacing.x, 0.0f));
  ImGui::BeginGroup();
  for (int line = 0; s < end; ++line) {
    const char* wrap = font->CalcWordWrapPositionA(scale, s, end, width);
    if (wrap <= s) wrap = s + 1;
    if (line == kMaxLines - 1 && wrap < end) {
      std::string rest(s, end);
      while (!rest.empty() && ImGui::CalcTextSize((rest + "...").c_str()).x > width) rest.pop_back();
      ImGui::TextUnformatted((rest + "...").c_str());
      cut = true;
      break;
    }
    ImGui::TextUnformatted(s, wrap);
    s = wrap;
    while (s < end && *s == ' ') ++s;
  }
  ImGui::EndGroup();
  ImGui::PopStyleVar();
  return cut;
}

bool PropertyPanel::rightButton(const char* text) {
  const float w = ImGui::CalcTextSize(text).x + ImGui::GetStyle().FramePadding.x * 2.0f;
  ImGui::SameLine(std::max(labelWidth_, ImGui::GetWindowContentRegionMax().x - w));
  return ImGui::SmallButton(text);
}

void PropertyPanel::label(Property& p) {
  const bool modified = !p.isDefault();
  std::vector<const PropertyLink*> links;
  if (p.owner())
    for (const auto& l : doc_.edited().links())
      if ((l.from.processor == p.owner()->id() && l.from.property == p.id()) ||
          (l.to.processor == p.owner()->id() && l.to.property == p.id()))
        links.push_back(&l);
  ImGui::AlignTextToFramePadding();
  ImGui::BeginGroup();
  ImGui::PushStyleColor(ImGuiCol_Text, modified ? IM_COL32(255, 255, 255, 255) : IM_COL32(175, 180, 190, 255));
  const bool cut = labelText(p.displayName(), labelWidth_ - 8.0f);
  ImGui::PopStyleColor();
  if (cut) cutLabels_.push_back((p.owner() ? p.owner()->id() + "." : std::string()) + p.id());
  // Under the name, inside the label column: never over the value.
  if (!links.empty()) ImGui::TextColored(ImVec4(1.0f, 0.62f, 0.15f, 1.0f), "(linked)");
  ImGui::EndGroup();
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::Text("%s", p.displayName().c_str());
    ImGui::Text("%s (%s)%s", p.id().c_str(), std::string(p.typeName()).c_str(), modified ? ", changed" : "");
    if (!p.description().empty()) ImGui::TextUnformatted(p.description().c_str());
    if (!p.unit().empty()) ImGui::Text("Unit: %s", p.unit().c_str());
    ImGui::TextDisabled("default: %s", p.defaultJson().dump().c_str());
    if (!p.visibilityCondition().empty()) ImGui::TextDisabled("applies when %s", p.visibilityCondition().c_str());
    for (auto* l : links)
      ImGui::Text("linked: %s %s %s", l->from.toString().c_str(), l->bidirectional ? "<->" : "->",
                  l->to.toString().c_str());
    ImGui::TextDisabled("right-click to reset");
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
  if (ImGui::BeginPopupContextItem("property_menu")) {
    if (ImGui::MenuItem("Reset to default", nullptr, false, modified)) {
      p.resetToDefault();
      changed();
    }
    if (p.owner() && ImGui::MenuItem("Copy path")) ImGui::SetClipboardText((p.owner()->id() + "." + p.id()).c_str());
    if (p.owner() && keyAction_ && !p.isDerived() && ImGui::MenuItem("Key the current value (timeline)"))
      keyAction_(p.owner()->id() + "." + p.id());
    ImGui::EndPopup();
  }
  ImGui::SameLine(labelWidth_);
  ImGui::SetNextItemWidth(-1.0f);
}

bool PropertyPanel::textField(const std::string& current, std::string& out) {
  const ImGuiID id = ImGui::GetID("##text");
  const std::string key = std::to_string(id);
  auto& buffer = textBuffers_[key];
  if (ImGui::GetActiveID() != id) buffer = current;
  const bool enter = ImGui::InputText("##text", &buffer, ImGuiInputTextFlags_EnterReturnsTrue);
  if ((enter || ImGui::IsItemDeactivatedAfterEdit()) && buffer != current) {
    out = buffer;
    return true;
  }
  return false;
}

void PropertyPanel::drawStatus(Processor& p) {
  // One line each, always drawn: the status (cut to the width, whole in the
  // tooltip), then the progress bar and Cancel, disabled while nothing runs.
  // Work starting or ending changes what they show, never where anything is.
  const auto status = p.status();
  const ImVec4 color = status.isError()                                      ? ImVec4(1.0f, 0.4f, 0.35f, 1.0f)
                       : status.kind() == ProcessorStatus::Kind::NotReady ? ImVec4(0.95f, 0.75f, 0.3f, 1.0f)
                       : status.isWorking()                               ? ImVec4(0.45f, 0.7f, 1.0f, 1.0f)
                                                                          : ImVec4(0.45f, 0.85f, 0.45f, 1.0f);
  const std::string text = status.toString();
  const float width = ImGui::GetContentRegionAvail().x;
  std::string shown = text;
  if (ImGui::CalcTextSize(shown.c_str()).x > width) {
    while (!shown.empty() && ImGui::CalcTextSize((shown + "...").c_str()).x > width) shown.pop_back();
    shown += "...";
  }
  ImGui::TextColored(color, "%s", shown.c_str());
  if (shown != text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
  const bool working = status.isWorking();
  ImGui::BeginDisabled(!working);
  ImGui::ProgressBar(working ? status.fraction() : 0.0f, ImVec2(-80.0f, 0.0f), working ? nullptr : "");
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(-1.0f, 0.0f))) p.cancel();
  ImGui::EndDisabled();
  uiTargets().recordLastItem("cancel:" + p.id());
  ImGui::TextDisabled("runs: %llu, last %.1f ms", static_cast<unsigned long long>(p.stats().runCount),
                      p.stats().lastRunTime.count() / 1000.0);
}

void PropertyPanel::draw(Processor* p) {
  current_ = p;
  cutLabels_.clear();
  if (!p) {
    ImGui::TextDisabled("Select a processor in the network to edit its properties.");
    return;
  }
  // The label column is a share of the panel's width.
  labelWidth_ = std::clamp(ImGui::GetContentRegionAvail().x * 0.42f, 90.0f, 300.0f);
  ImGui::Text("%s", p->id().c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("%s (%s)", p->info().displayName.c_str(), p->info().type.c_str());
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("%s", p->info().description.c_str());
  ImGui::PopTextWrapPos();
  drawStatus(*p);
  ImGui::Separator();
  ImGui::BeginChild("property_list");
  std::vector<const Property*> hidden;
  const Processor* group = p;
  for (Property* prop : p->properties()) {
    if (!prop->isVisible()) {
      hidden.push_back(prop);
      continue;
    }
    // A composite's properties come in groups, one per inner processor.
    if (prop->owner() && prop->owner() != group) {
      group = prop->owner();
      ImGui::Spacing();
      ImGui::TextColored(ImVec4(0.6f, 0.75f, 0.95f, 1.0f), "%s", group == p ? p->id().c_str() : group->id().c_str());
      ImGui::Separator();
    }
    ImGui::PushID(prop->owner() && prop->owner() != p ? (prop->owner()->id() + "." + prop->id()).c_str()
                                                       : prop->id().c_str());
    // A derived property is computed by its processor: shown, not edited.
    ImGui::BeginDisabled(prop->isDerived());
    prop->accept(*this);
    ImGui::EndDisabled();
    uiTargets().recordLastItem("property:" + p->id() + "." + prop->id());
    ImGui::PopID();
  }
  if (p->properties().empty()) ImGui::TextDisabled("no properties");
  if (!hidden.empty()) {
    ImGui::Spacing();
    ImGui::TextDisabled("%zu more that do not apply now", hidden.size());
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      for (const Property* h : hidden)
        ImGui::Text("%s: when %s", h->displayName().c_str(), h->visibilityCondition().c_str());
      ImGui::EndTooltip();
    }
  }
  ImGui::EndChild();
}

void PropertyPanel::visit(BoolProperty& p) {
  label(p);
  bool v = p.get();
  if (ImGui::Checkbox("##value", &v)) {
    p.set(v);
    changed();
  }
}

void PropertyPanel::visit(NumericProperty<int>& p) { label(p); if (numericWidget(p)) changed(); }
void PropertyPanel::visit(NumericProperty<float>& p) { label(p); if (numericWidget(p)) changed(); }
void PropertyPanel::visit(NumericProperty<glm::ivec2>& p) { label(p); if (numericWidget(p)) changed(); }
void PropertyPanel::visit(NumericProperty<glm::ivec3>& p) { label(p); if (numericWidget(p)) changed(); }
void PropertyPanel::visit(NumericProperty<glm::vec2>& p) { label(p); if (numericWidget(p)) changed(); }
void PropertyPanel::visit(NumericProperty<glm::vec3>& p) { label(p); if (numericWidget(p)) changed(); }
void PropertyPanel::visit(NumericProperty<glm::vec4>& p) { label(p); if (numericWidget(p)) changed(); }

void PropertyPanel::visit(OptionProperty& p) {
  label(p);
  const int index = p.selectedIndex();
  const auto& options = p.options();
  const char* preview = index >= 0 && index < static_cast<int>(options.size()) ? options[index].label.c_str() : "";
  if (ImGui::BeginCombo("##value", preview)) {
    for (int i = 0; i < static_cast<int>(options.size()); ++i) {
      const bool picked = ImGui::Selectable(options[i].label.c_str(), i == index);
      uiTargets().recordLastItem("option:" + options[i].label);
      if (picked && i != index) {
        p.select(i);
        changed();
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", options[i].id.c_str());
    }
    ImGui::EndCombo();
  }
}

void PropertyPanel::visit(StringProperty& p) {
  label(p);
  std::string text;
  if (textField(p.get(), text)) {
    p.set(text);
    changed();
  }
}

void PropertyPanel::choose(FilePathProperty& p, const std::filesystem::path& file) {
  // The choice selects the source that reads it (a phantom source becomes a
  // file source): what is picked is what is read, and the log says so.
  const OptionProperty* selected = p.choose(file);
  changed();
  const std::string where = p.owner() ? p.owner()->id() + "." + p.id() : p.id();
  std::string text = where + ": chose " + (file.empty() ? std::string("no file") : file.string());
  if (selected) {
    const int i = selected->selectedIndex();
    text += "; " + selected->id() + " is now '" + (i >= 0 ? selected->options()[i].label : selected->get()) + "'";
  }
  log_.info(text);
}

void PropertyPanel::visit(FilePathProperty& p) {
  label(p);
  ImGui::SetNextItemWidth(-40.0f);
  std::string text;
  if (textField(p.get().string(), text)) choose(p, text);
  if (p.owner()) uiTargets().recordLastItem("field:" + p.owner()->id() + "." + p.id());
  ImGui::SameLine();
  const bool pick = ImGui::Button("...");
  if (p.owner()) uiTargets().recordLastItem("pick:" + p.owner()->id() + "." + p.id());
  if (pick) {
    const std::string path = p.owner() ? p.owner()->id() + "." + p.id() : p.id();
    files_.open("Choose " + p.displayName(), p.takesFolders() ? FileDialog::Mode::OpenFileOrFolder : FileDialog::Mode::Open,
                p.filter(), p.get(),
                [this, path](const std::filesystem::path& file) {
                  outputs_.allowFile(file);
                  auto parts = splitPath(path);
                  if (!parts) return;
                  if (auto* prop = dynamic_cast<FilePathProperty*>(
                          doc_.edited().findProperty(PropertyPath{parts->first, parts->second})))
                    choose(*prop, file);
                });
  }
}

void PropertyPanel::visit(ColorProperty& p) {
  label(p);
  glm::vec4 c = p.get();
  if (ImGui::ColorEdit4("##value", &c.r, ImGuiColorEditFlags_AlphaBar | ImGuiColorEditFlags_Float)) {
    p.set(c);
    changed();
  }
}

void PropertyPanel::visit(CameraProperty& p) {
  ImGui::AlignTextToFramePadding();
  const bool open = ImGui::TreeNodeEx(p.displayName().c_str(), ImGuiTreeNodeFlags_AllowItemOverlap);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("drag in the canvas to rotate, wheel to zoom");
  if (rightButton("Reset")) {
    p.resetToDefault();
    changed();
  }
  if (!open) return;
  Camera c = p.get();
  bool edited = false;
  auto row = [&](const char* name, auto&& widget) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(name);
    ImGui::SameLine(labelWidth_);
    ImGui::SetNextItemWidth(-1.0f);
    edited |= widget();
  };
  row("eye", [&] { return ImGui::DragFloat3("##eye", &c.eye.x, 1.0f); });
  row("centre", [&] { return ImGui::DragFloat3("##center", &c.center.x, 1.0f); });
  row("up", [&] { return ImGui::DragFloat3("##up", &c.up.x, 0.01f); });
  row("field of view", [&] { return ImGui::SliderFloat("##fov", &c.fovY, 1.0f, 150.0f, "%.1f deg"); });
  row("near / far", [&] { return ImGui::DragFloatRange2("##clip", &c.nearPlane, &c.farPlane, 1.0f, 0.001f, 1e6f); });
  if (edited && !p.fromJson(nlohmann::json(c))) changed();
  ImGui::TreePop();
}

void PropertyPanel::visit(TransferFunctionProperty& p) {
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(p.displayName().c_str());
  if (rightButton("Reset")) {
    p.resetToDefault();
    changed();
  }
  std::shared_ptr<const Volume> volume = p.owner() ? inputVolume(*p.owner()) : nullptr;
  if (tfEditor_.draw(p, histogram_.get(volume, p.channel()))) changed();
}

void PropertyPanel::visit(LabelSettingsProperty& p) {
  label(p);
  // Without its input the processor's last labels are not the input's.
  const bool hasInput = p.owner() && p.owner()->status().kind() != ProcessorStatus::Kind::NotReady;
  const std::string path = p.owner() ? p.owner()->id() + "." + p.id() : p.id();
  if (labelSettings_.draw(p, path, hasInput)) changed();
}

void PropertyPanel::visitOther(Property& p) {
  label(p);
  // A module's widget for its own property type, else the value as JSON text.
  if (const auto* entry = widgets_.find(p.typeName())) {
    if (entry->widget(p, {ImGui::GetCurrentContext(), ImGui::GetContentRegionAvail().x})) changed();
    return;
  }
  std::string text;
  if (textField(p.toJson().dump(), text)) {
    if (auto err = p.setFromString(text)) ImGui::SetTooltip("%s", err->c_str());
    else changed();
  }
}

}  // namespace voxflow::editor
