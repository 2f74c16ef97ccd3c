#include "time_control.h"

#include <imgui.h>

#include <algorithm>

#include "voxflow/numeric_property.h"
#include "voxflow/ports/volume_sequence_port.h"

namespace voxflow::editor {
namespace {

IntProperty* intProperty(Network& net, const std::string& path) {
  auto parts = splitPath(path);
  if (!parts) return nullptr;
  return dynamic_cast<IntProperty*>(net.findProperty(PropertyPath{parts->first, parts->second}));
}

// The step count of a volume sequence the processor makes or gets.
std::optional<int> sequenceLength(const Processor& p) {
  for (Outport* o : p.outports())
    if (o->dataType() == DataTraits<VolumeSequence>::name() && o->hasData())
      return static_cast<int>(static_cast<const VolumeSequenceOutport*>(o)->data()->size());
  for (Inport* i : p.inports())
    if (i->dataType() == DataTraits<VolumeSequence>::name() && i->hasData())
      return static_cast<int>(static_cast<const VolumeSequenceInport*>(i)->data()->size());
  return std::nullopt;
}

}  // namespace

std::vector<std::string> TimeControl::candidates(const Network& net) {
  std::vector<std::string> out;
  for (const auto& p : net.processors())
    for (Property* prop : p->properties())
      if (dynamic_cast<IntProperty*>(prop)) out.push_back(p->id() + "." + prop->id());
  return out;
}

std::string TimeControl::target() const {
  Network& net = doc_.network();
  if (!chosen_.empty() && intProperty(net, chosen_)) return chosen_;
  for (const auto& p : net.processors())
    for (Property* prop : p->properties())
      if (dynamic_cast<IntProperty*>(prop) && (prop->id() == "timestep" || prop->id() == "current"))
        return p->id() + "." + prop->id();
  return {};
}

void TimeControl::setTarget(const std::string& path) {
  if (!path.empty() && !intProperty(doc_.network(), path))
    throw ActionError("'" + path + "' is not an int property, so it cannot be the time target");
  chosen_ = path;
}

std::pair<int, int> TimeControl::range() const {
  const std::string t = target();
  IntProperty* prop = t.empty() ? nullptr : intProperty(doc_.network(), t);
  if (!prop) return {0, 0};
  if (auto n = sequenceLength(*prop->owner())) return {0, std::max(0, *n - 1)};
  return {prop->minValue(), std::min(prop->maxValue(), prop->minValue() + 99)};
}

void TimeControl::setTime(int step) {
  const std::string t = target();
  if (t.empty()) throw ActionError("there is no time target (no int property named 'timestep' or 'current')");
  const auto [lo, hi] = range();
  actions_.setPropertyJson(t, std::clamp(step, lo, hi));
}

void TimeControl::draw(double dt) {
  const std::string t = target();
  IntProperty* prop = t.empty() ? nullptr : intProperty(doc_.network(), t);
  ImGui::BeginDisabled(prop == nullptr);
  if (ImGui::Button(playing_ ? "Pause" : "Play", ImVec2(52, 0))) playing_ = !playing_;
  ImGui::SameLine();
  const auto [lo, hi] = range();
  int step = prop ? prop->get() : 0;
  ImGui::SetNextItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - 720.0f));
  if (ImGui::SliderInt("##time", &step, lo, std::max(lo, hi), "time step %d")) {
    try {
      setTime(step);
    } catch (const std::exception& e) {
      log_.error(e.what());
    }
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::DragFloat("##speed", &speed_, 0.1f, 0.1f, 60.0f, "%.1f steps/s");
  ImGui::SameLine();
  ImGui::Checkbox("loop", &loop_);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(200);
  const std::string preview = t.empty() ? "no time target" : (chosen_.empty() ? t + " (auto)" : t);
  if (ImGui::BeginCombo("##target", preview.c_str())) {
    if (ImGui::Selectable("automatic (timestep / current)", chosen_.empty())) chosen_.clear();
    for (const auto& c : candidates(doc_.network()))
      if (ImGui::Selectable(c.c_str(), c == chosen_)) chosen_ = c;
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the int property the time slider drives; link it to other processors' time steps");

  if (!prop) {
    playing_ = false;
    return;
  }
  if (playing_) {
    accumulator_ += dt * speed_;
    if (accumulator_ >= 1.0) {
      accumulator_ = std::min(accumulator_ - 1.0, 1.0);  // at most one step per frame: every step is shown
      int next = prop->get() + 1;
      if (next > hi) {
        if (loop_) next = lo;
        else {
          next = hi;
          playing_ = false;
        }
      }
      try {
        setTime(next);
      } catch (const std::exception& e) {
        log_.error(e.what());
        playing_ = false;
      }
    }
  } else {
    accumulator_ = 0.0;
  }
}

}  // namespace voxflow::editor
