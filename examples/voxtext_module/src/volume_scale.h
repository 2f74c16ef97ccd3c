#pragma once
// VolumeScale: multiplies every voxel by `factor` (float32 out).
//
// Its property was called `gain` in version 1 of this module; version 2
// calls it `factor`. The module's migration (module.cpp) renames it in
// workspaces saved with version 1, so they open with the value they saved.
#include "voxflow/graph/processor.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/properties/numeric_property.h"

namespace voxtext {

class VolumeScale : public voxflow::Processor {
 public:
  static const voxflow::ProcessorInfo processorInfo;
  VolumeScale();

 protected:
  void process(voxflow::EvaluationContext& ctx) override;

 private:
  voxflow::VolumeInport in_{"volume"};
  voxflow::VolumeOutport out_{"volume"};
  voxflow::FloatProperty factor_{"factor", "Factor", 1.0f, -1000.0f, 1000.0f};
};

}  // namespace voxtext
