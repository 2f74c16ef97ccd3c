#pragma once
// @NAME@: a volume operation (volume in, volume out), scaffolded by
// `voxflow new-processor --kind volume`. It starts as a working example to
// replace: it maps the values through a window [low, high] of the data
// range onto [0, 1] (below low: 0, above high: 1), as a float32 volume on
// the same grid. Rewrite this comment, the description in @SNAKE@.cpp, the
// ports, the properties and process() to say and do what @NAME@ does.
//
// As scaffolded (the example):
// Inports:    volume (Volume)
// Outports:   volume (Volume)  float32, same grid, spacing and placement
// Properties: low  (float 0..1, of the input's data range; default 0.25)
//             high (float 0..1; default 0.75; a window with high <= low is a step at low)
// Re-runs when the input or a property changes.
#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/graph/processor.h"

namespace plugin {

class @NAME@ : public voxflow::Processor {
 public:
  static const voxflow::ProcessorInfo processorInfo;
  @NAME@();

 protected:
  void process(voxflow::EvaluationContext& ctx) override;

 private:
  voxflow::VolumeInport in_{"volume", "The input volume"};
  voxflow::VolumeOutport out_{"volume", "The result (example: the windowed values in [0, 1])"};
  voxflow::FloatProperty low_{"low", "Low", 0.25f, 0.0f, 1.0f};
  voxflow::FloatProperty high_{"high", "High", 0.75f, 0.0f, 1.0f};
};

}  // namespace plugin
