#include "volume/time_step_selector/time_step_selector.h"

#include <algorithm>
#include <stdexcept>
#include <string>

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
  const int count = static_cast<int>(sequence->size());
  // The slider spans the steps there are (a drag over the declared 0..4095
  // would jump thousands of steps, wrapped out of sight).
  current_.setDataRange(0, std::max(0, count - 1));
  // `current` is the step a legend names: a current beyond the series
  // would be shown wrapped or clamped while the legend printed the number
  // given. Only current + offset (the neighbours) follows boundary.
  if (current_.get() < 0 || current_.get() >= count) {
    throw std::runtime_error("current step " + std::to_string(current_.get()) + " is not a step of this series (0.." +
                             std::to_string(count - 1) + "): set current between 0 and " + std::to_string(count - 1));
  }
  selected_ = resolveStep(current_.get(), offset_.get(), static_cast<int>(sequence->size()), boundary_.is("wrap"));
  out_.setData(sequence->step(static_cast<std::size_t>(selected_)));
}

}  // namespace voxflow
