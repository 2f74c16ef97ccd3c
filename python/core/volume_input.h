#pragma once
// VolumeInput: where a volume made in Python (numpy) enters a network. The
// data is set from Python (`net["input"].set_volume(...)`), not from a
// property, so a workspace saves the processor but not its data.
//
// Outports:
//   sequence (VolumeSequence)  every time step (a single volume is one step)
//   volume (Volume)            the step chosen by `timestep`
// Properties:
//   timestep  which step `volume` shows (clamped to the steps there are)
//
// Setting data or choosing another step re-runs it; it copies nothing (the
// ports share the volumes Python made).
#include <memory>

#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/ports/volume_sequence_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow::python {

class VolumeInput : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  VolumeInput();

  void setSequence(std::shared_ptr<const VolumeSequence> sequence);
  const std::shared_ptr<const VolumeSequence>& sequence() const { return sequence_; }

 protected:
  void process(EvaluationContext& ctx) override;
  std::optional<std::string> notReadyReason() const override;

 private:
  VolumeSequenceOutport sequenceOut_{"sequence", "Every time step"};
  VolumeOutport volumeOut_{"volume", "The chosen time step"};
  IntProperty timestep_{"timestep", "Time step", 0, 0, 4095};
  std::shared_ptr<const VolumeSequence> sequence_;
};

}  // namespace voxflow::python
