#include "volume/time_step_selector/time_step_selector.h"

#include <algorithm>

namespace voxflow {

const ProcessorInfo TimeStepSelector::processorInfo{
    "TimeStepSelector", "Time Step Selector", "Time",
    "Picks the time step current + offset of a sequence (clamped or wrapped at the ends); link `current` "
    "across selectors to move them together."};

TimeStepSelector::TimeStepSelector() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(current_);
  addProperty(offset_);
  addProperty(boundary_);
  current_.document(
      "The current time step; the step passed on is current + offset. Link it across selectors so that one current "
      "time moves them all; it is the network's time unless the workspace names another.");
  offset_.document(
      "Added to current: negative picks a preceding step, positive a succeeding one (what lies outside the series "
      "follows boundary).",
      "steps");
  boundary_.document(
      "What current + offset outside the series means: clamp takes the first or last step, wrap counts on modulo the "
      "number of steps (cyclic data such as a heart beat).");
  current_.setTimeOffer(Property::TimeOffer::Yes);  // the network's time, unless the workspace names another
}

int TimeStepSelector::resolveStep(int current, int offset, int count, bool wrap) {
  if (count <= 0) return -1;
  const int t = current + offset;
  if (wrap) return ((t % count) + count) % count;
  return std::clamp(t, 0, count - 1);
}

void TimeStepSelector::process(EvaluationContext&) {
  const auto sequence = in_.data();
  selected_ = resolveStep(current_.get(), offset_.get(), static_cast<int>(sequence->size()), boundary_.is("wrap"));
  // The slider spans the steps there are (a drag over the declared 0..4095
  // would jump thousands of steps, wrapped out of sight).
  current_.setDataRange(0, std::max(0, static_cast<int>(sequence->size()) - 1));
  out_.setData(sequence->step(static_cast<std::size_t>(selected_)));
}

}  // namespace voxflow
