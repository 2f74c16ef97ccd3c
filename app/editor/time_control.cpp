#include "time_control.h"

#include <imgui.h>

#include <algorithm>

#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/volume_sequence_port.h"

namespace voxflow::editor {
namespace {

// The step count of a volume sequence the processor makes or gets.
std::optional<int> sequenceLength(const Processor& p) {
  for (Outport* o : p.outports())
    if (o->dataType() == DataTraits<VolumeSequence>::name() && o->hasData())
      return static_cast<int>(std::static_pointer_cast<const VolumeSequence>(o->anyData())->size());
  for (Inport* i : p.inports())
    if (i->dataType() == DataTraits<VolumeSequence>::name() && i->hasData())
      return static_cast<int>(std::static_pointer_cast<const VolumeSequence>(i->connections().front()->anyData())->size());
  return std::nullopt;
}

// Where the property is reached from the top: "proc.prop" (a composite's
// exposed property is its inner processor's, listed under the composite).
std::string pathOf(const Network& net, const Property* prop) {
  for (const auto& p : net.processors())
    for (const Property* q : p->properties())
      if (q == prop) return p->id() + "." + prop->id();
  return {};
}

// The top-level processor that lists the property.
const Processor* listedBy(const Network& net, const Property* prop) {
  for (const auto& p : net.processors())
    for (const Property* q : p->properties())
      if (q == prop) return p.get();
  return nullptr;
}

}  // namespace

std::vector<std::string> TimeControl::candidates(const Network& net) {
  std::vector<std::string> out;
  for (const auto& p : net.processors())
    for (Property* prop : p->properties())
      if (dynamic_cast<IntProperty*>(prop)) out.push_back(p->id() + "." + prop->id());
  return out;
}

std::vector<std::string> TimeControl::targets() const {
  const Network& net = doc_.network();
  std::vector<std::string> out;
  for (const Property* p : net.timeProperties())
    if (auto path = pathOf(net, p); !path.empty()) out.push_back(path);
  return out;
}

void TimeControl::setTarget(const std::string& path) { actions_.setTimeTarget(path); }

std::pair<int, int> TimeControl::range() const {
  const Network& net = doc_.network();
  const auto props = net.timeProperties();
  if (props.empty()) return {0, 0};
  auto* prop = dynamic_cast<const IntProperty*>(props.front());
  if (!prop) return {0, 0};
  if (const Processor* owner = listedBy(net, prop))
    if (auto n = sequenceLength(*owner)) return {0, std::max(0, *n - 1)};
  return {prop->minValue(), std::min(prop->maxValue(), prop->minValue() + 99)};
}

void TimeControl::setTime(int step) {
  const auto paths = targets();
  if (paths.empty())
    throw ActionError("nothing drives time: no TimeStepSelector or MotionEdges, and no time target is chosen");
  const auto [lo, hi] = range();
  actions_.setTime(std::clamp(step, lo, hi));
}

void TimeControl::draw(double dt, bool shown) {
  const auto paths = targets();
  const auto props = doc_.network().timeProperties();
  auto* prop = props.empty() ? nullptr : dynamic_cast<IntProperty*>(props.front());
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
  const bool automatic = doc_.network().timeTargets().empty();
  std::string preview = paths.empty() ? "no time target" : paths.front();
  if (paths.size() > 1) preview += " +" + std::to_string(paths.size() - 1);
  if (automatic && !paths.empty()) preview += " (auto)";
  if (ImGui::BeginCombo("##target", preview.c_str())) {
    auto choose = [&](const std::string& path) {
      try {
        setTarget(path);
      } catch (const std::exception& e) {
        log_.error(e.what());
      }
    };
    if (ImGui::Selectable("automatic (time step selectors)", automatic)) choose({});
    for (const auto& c : candidates(doc_.network()))
      if (ImGui::Selectable(c.c_str(), !automatic && paths.size() == 1 && c == paths.front())) choose(c);
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("what the time slider drives; a choice is saved with the workspace");

  if (!prop) {
    playing_ = false;
    return;
  }
  if (playing_) {
    if (shown) accumulator_ += dt * speed_;
    if (shown && accumulator_ >= 1.0) {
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
