#include "volume_scale.h"

#include <cstring>

namespace voxtext {

const voxflow::ProcessorInfo VolumeScale::processorInfo{"VolumeScale", "Volume Scale", "Volume Operation",
                                                        "Multiplies every voxel by a factor (float32 out)."};

VolumeScale::VolumeScale() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(factor_);
}

void VolumeScale::process(voxflow::EvaluationContext&) {
  const voxflow::Volume& v = *in_.data();
  const glm::ivec3 d = v.dimensions();
  std::vector<std::byte> bytes(static_cast<std::size_t>(d.x) * d.y * d.z * sizeof(float));
  std::size_t i = 0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x, ++i) {
        const float value = static_cast<float>(v.valueAt(x, y, z)) * factor_.get();
        std::memcpy(bytes.data() + i * sizeof(float), &value, sizeof value);
      }
  auto out = std::make_shared<voxflow::Volume>(d, voxflow::VoxelType::Float32, std::move(bytes), v.spacing());
  out->setModelToWorld(v.modelToWorld());
  out_.setData(std::move(out));
}

}  // namespace voxtext
