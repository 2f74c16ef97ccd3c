// A plugin built against voxflow::core alone (no GL headers, no GL
// libraries): the proof that a processor that only computes on volumes needs
// nothing of the GL layer. tests/unit/test_core_plugin.cpp loads it, runs it
// in a network on a phantom and checks its numbers; test_core_links.cpp
// checks that neither it nor libvoxflow-core.so needs libGL or libEGL.
//
// VolumeThreshold
//   Inports:    volume (Volume)
//   Outports:   mask (Volume)   uint8, 1 where the voxel is selected, else 0;
//                               same grid, spacing and placement as the input
//   Properties: threshold (float 0..1, of the input's data range; default 0.5)
//               invert    (bool: select the voxels at or below instead)
//   Re-runs when the input or a property changes.
#include <memory>
#include <vector>

#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/plugin/module.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/graph/processor.h"
#include "voxflow/plugin/module_registry.h"

namespace {

class VolumeThreshold : public voxflow::Processor {
 public:
  static inline const voxflow::ProcessorInfo processorInfo{
      "VolumeThreshold", "Volume Threshold", "Volume Operation",
      "A mask of the voxels above a fraction of the data range (test plugin linked to the core library only)."};
  VolumeThreshold() : Processor(processorInfo) {
    addPort(in_);
    addPort(out_);
    addProperty(threshold_);
    addProperty(invert_);
  }

 protected:
  void process(voxflow::EvaluationContext&) override {
    const auto& v = *in_.data();
    const glm::ivec3 d = v.dimensions();
    std::vector<std::byte> mask(v.voxelCount());
    const float t = threshold_.get();
    const bool invert = invert_.get();
    std::size_t i = 0;
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x, ++i)
          mask[i] = std::byte((v.normalizedAt(x, y, z) > t) != invert ? 1 : 0);
    auto out = std::make_shared<voxflow::Volume>(d, voxflow::VoxelType::UInt8, std::move(mask), v.spacing());
    out->setModelToWorld(v.modelToWorld());
    out->setDataRange({0.0, 1.0});
    out_.setData(std::move(out));
  }

 private:
  voxflow::VolumeInport in_{"volume", "The volume to threshold"};
  voxflow::VolumeOutport out_{"mask", "1 where selected, 0 elsewhere (uint8)"};
  voxflow::FloatProperty threshold_{"threshold", "Threshold", 0.5f, 0.0f, 1.0f};
  voxflow::BoolProperty invert_{"invert", "Invert", false};
};

void registerProcessors(voxflow::ModuleRegistry& registry) { registry.addProcessor<VolumeThreshold>(); }

}  // namespace

VOXFLOW_MODULE("volume-threshold", 1, "a GL-free test plugin: thresholds volumes", &registerProcessors)
