#include "voxflow/sortlast/brick_volume.h"

#include <cstring>
#include <stdexcept>
#include <vector>

namespace voxflow::sortlast {

std::shared_ptr<const Volume> keepBox(const Volume& v, const Box& keep) {
  if (v.channels() != 1) throw std::invalid_argument("distributed rendering draws one-channel volumes");
  const glm::ivec3 d = v.dimensions();
  const std::size_t size = voxelSize(v.voxelType());
  auto index = [&](int x, int y, int z) { return (static_cast<std::size_t>(z) * d.y + y) * d.x + x; };
  std::size_t smallest = 0;
  double low = v.valueAt(0, 0, 0);
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x)
        if (const double value = v.valueAt(x, y, z); value < low) {
          low = value;
          smallest = index(x, y, z);
        }
  const auto bytes = v.bytes();
  std::vector<std::byte> out(bytes.begin(), bytes.end());
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        const bool inside = x >= keep.lo.x && x < keep.hi.x && y >= keep.lo.y && y < keep.hi.y && z >= keep.lo.z &&
                            z < keep.hi.z;
        if (!inside) std::memcpy(out.data() + index(x, y, z) * size, bytes.data() + smallest * size, size);
      }
  auto result = std::make_shared<Volume>(d, v.voxelType(), std::move(out), v.spacing());
  result->setModelToWorld(v.modelToWorld());
  result->setDataRange(v.dataRange());
  result->setLabels(v.labels());
  return result;
}

}  // namespace voxflow::sortlast
