#include "voxflow/sortlast/brick_volume.h"

#include <cstring>
#include <stdexcept>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace voxflow::sortlast {

std::shared_ptr<const Volume> cropBox(const Volume& v, const Box& box) {
  const glm::ivec3 d = v.dimensions();
  if (glm::any(glm::lessThan(box.lo, glm::ivec3(0))) || glm::any(glm::greaterThan(box.hi, d)) ||
      glm::any(glm::lessThanEqual(box.hi, box.lo)))
    throw std::invalid_argument("the brick is not a box inside the volume");
  const std::size_t voxel = voxelSize(v.voxelType()) * static_cast<std::size_t>(v.channels());
  const glm::ivec3 size = box.size();
  const std::size_t row = static_cast<std::size_t>(size.x) * voxel;
  std::vector<std::byte> out(static_cast<std::size_t>(box.voxels()) * voxel);
  const auto bytes = v.bytes();
  for (int z = 0; z < size.z; ++z)
    for (int y = 0; y < size.y; ++y) {
      const std::size_t from =
          ((static_cast<std::size_t>(box.lo.z + z) * d.y + static_cast<std::size_t>(box.lo.y + y)) * d.x + box.lo.x) *
          voxel;
      std::memcpy(out.data() + (static_cast<std::size_t>(z) * size.y + y) * row, bytes.data() + from, row);
    }
  auto result = std::make_shared<Volume>(size, v.voxelType(), v.channels(), std::move(out), v.spacing());
  // Its unit cube onto the voxels it covers in the whole's.
  const glm::vec3 dims(d);
  result->setModelToWorld(v.modelToWorld() * glm::translate(glm::mat4(1.0f), glm::vec3(box.lo) / dims) *
                          glm::scale(glm::mat4(1.0f), glm::vec3(size) / dims));
  result->setDataRange(v.dataRange());
  result->setLabels(v.labels());
  return result;
}

}  // namespace voxflow::sortlast
