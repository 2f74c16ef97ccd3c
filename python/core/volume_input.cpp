#include "core/volume_input.h"

#include <algorithm>

namespace voxflow::python {

const ProcessorInfo VolumeInput::processorInfo{
    "VolumeInput", "Volume Input (Python)", "Data Input",
    "A volume or time series made in Python from numpy arrays (set with set_volume)."};

VolumeInput::VolumeInput() : Processor(processorInfo) {
  addPort(sequenceOut_);
  addPort(volumeOut_);
  addProperty(timestep_);
}

void VolumeInput::setSequence(std::shared_ptr<const VolumeSequence> sequence) {
  sequence_ = std::move(sequence);
  invalidate();
}

std::optional<std::string> VolumeInput::notReadyReason() const {
  if (!sequence_) return "no data: set it from Python with set_volume()";
  return std::nullopt;
}

void VolumeInput::process(EvaluationContext&) {
  sequenceOut_.setData(sequence_);
  const int last = static_cast<int>(sequence_->size()) - 1;
  timestep_.setDataRange(0, last);  // the steps there are: what net.time is checked against
  volumeOut_.setData(sequence_->step(static_cast<std::size_t>(std::clamp(timestep_.get(), 0, last))));
}

}  // namespace voxflow::python
