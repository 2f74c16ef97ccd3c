#pragma once
// TimeStepSelector: one time step of a sequence, at `current + offset`.
//
// The paper's motion techniques (§3) render the current step together with
// N preceding and M succeeding ones; each of those renderings starts at a
// selector with its own offset (-3 .. +3). Link the `current` properties of
// all selectors (Network::addLink, bidirectional) and one "current time"
// moves them all; `offset` stays per selector.
//
// Inport:   sequence (VolumeSequence)
// Outport:  volume (Volume)   the step itself (shared, not copied: a step
//                             already on the GPU stays there)
// Properties:
//   current   int 0..4095   the current time step; offers itself as the
//                           network's time (Network::timeProperties)
//   offset    int -64..64   added to current (negative: preceding steps)
//   boundary  clamp | wrap  what current + offset outside 0..n-1 means:
//                           the first/last step, or modulo n (cyclic data
//                           such as a heart beat)
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/ports/volume_sequence_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

class TimeStepSelector : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  TimeStepSelector();

  // The step index for `current + offset` in a sequence of `count` steps.
  static int resolveStep(int current, int offset, int count, bool wrap);
  // The step chosen by the last run (-1 before).
  int selectedStep() const { return selected_; }

  IntProperty& current() { return current_; }
  IntProperty& offset() { return offset_; }

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  VolumeSequenceInport in_{"sequence", "The time steps"};
  VolumeOutport out_{"volume", "The step at current + offset"};
  IntProperty current_{"current", "Current step", 0, 0, 4095};
  IntProperty offset_{"offset", "Offset", 0, -64, 64};
  OptionProperty boundary_{"boundary", "At the ends", {{"clamp", "Clamp to the first/last step"}, {"wrap", "Wrap around"}},
                           "clamp"};
  int selected_ = -1;
};

}  // namespace voxflow
