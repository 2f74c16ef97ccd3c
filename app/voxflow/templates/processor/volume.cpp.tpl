#include "@SNAKE@.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace plugin {

const voxflow::ProcessorInfo @NAME@::processorInfo{
    "@NAME@", "@TITLE@", "Volume Operation",
    "A volume operation (scaffold example, to replace: maps a window of the data range onto [0, 1])."};

@NAME@::@NAME@() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(low_);
  addProperty(high_);
}

void @NAME@::process(voxflow::EvaluationContext&) {
  const voxflow::Volume& in = *in_.data();
  const glm::ivec3 d = in.dimensions();
  const float low = low_.get(), width = high_.get() - low_.get();
  std::vector<std::byte> bytes(in.voxelCount() * sizeof(float));
  std::size_t i = 0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x, ++i) {
        const float n = in.normalizedAt(x, y, z);
        const float v = width > 0.0f ? std::clamp((n - low) / width, 0.0f, 1.0f) : (n > low ? 1.0f : 0.0f);
        std::memcpy(bytes.data() + i * sizeof(float), &v, sizeof(float));
      }
  auto out = std::make_shared<voxflow::Volume>(d, voxflow::VoxelType::Float32, std::move(bytes), in.spacing());
  out->setModelToWorld(in.modelToWorld());
  out->setDataRange({0.0, 1.0});
  out_.setData(std::move(out));
}

}  // namespace plugin
