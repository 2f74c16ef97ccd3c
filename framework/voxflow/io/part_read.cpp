#include "voxflow/io/part_read.h"

#include <istream>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "voxflow/data/volume.h"
#include "voxflow/io/model_to_world.h"
#include "voxflow/io/voxel_buffer.h"

namespace voxflow {

glm::mat4 boxModelToWorld(const glm::mat4& whole, glm::ivec3 wholeDims, const VoxelBox& box) {
  const glm::vec3 dims(wholeDims);
  return whole * glm::translate(glm::mat4(1.0f), glm::vec3(box.lo) / dims) *
         glm::scale(glm::mat4(1.0f), glm::vec3(box.size()) / dims);
}

PartRead::PartRead(BoxOf boxOf, WholeRange wholeRange) : boxOf_(std::move(boxOf)), wholeRange_(std::move(wholeRange)) {}

VoxelBox PartRead::box(glm::ivec3 wholeDims) const {
  const VoxelBox b = boxOf_(wholeDims);
  if (!b.isInside(wholeDims)) throw std::logic_error("PartRead: the box to read is not inside the grid");
  return b;
}

void PartRead::place(const std::vector<std::shared_ptr<Volume>>& steps, glm::ivec3 wholeDims, const VoxelBox& box,
                     const glm::mat4& wholeModelToWorld, bool centred) {
  const glm::mat4 whole = centred ? glm::mat4(centredAtOrigin(glm::dmat4(wholeModelToWorld))) : wholeModelToWorld;
  for (const auto& v : steps) v->setModelToWorld(boxModelToWorld(whole, wholeDims, box));
  read_ = Read{wholeDims, box, whole};
}

void PartRead::agreeOnRange(const std::vector<std::shared_ptr<Volume>>& steps) const {
  if (steps.empty()) return;
  // The steps already share one range (withSharedDataRange): one question.
  const glm::dvec2 range = wholeRange_(steps.front()->dataRange());
  for (const auto& v : steps) v->setDataRange(range);
}

SequentialBytes sequentialBytes(std::istream& in) {
  return {[&in](std::uint64_t n) -> std::uint64_t {
            in.seekg(static_cast<std::streamoff>(n), std::ios::cur);
            return in ? n : 0;
          },
          [&in](std::byte* dst, std::size_t n) -> std::size_t {
            in.read(reinterpret_cast<char*>(dst), static_cast<std::streamsize>(n));
            return static_cast<std::size_t>(in.gcount());
          }};
}

std::vector<std::vector<std::byte>> readBoxOfSteps(const std::filesystem::path& path, const SequentialBytes& source,
                                                   glm::ivec3 dims, std::size_t voxelBytes, int steps,
                                                   const VoxelBox& box) {
  const glm::ivec3 size = box.size();
  const std::uint64_t row = static_cast<std::uint64_t>(dims.x) * voxelBytes;
  const std::uint64_t slice = row * static_cast<std::uint64_t>(dims.y);
  const std::uint64_t step = slice * static_cast<std::uint64_t>(dims.z);
  const std::size_t keptRow = static_cast<std::size_t>(size.x) * voxelBytes;
  std::uint64_t at = 0;  // the source's position, from the first voxel
  const auto moveTo = [&](std::uint64_t offset) {
    if (offset > at && source.skip(offset - at) != offset - at)
      throw std::runtime_error(path.string() + ": the voxels ended before the part to read (did the file change?)");
    at = offset;
  };
  std::vector<std::vector<std::byte>> out;
  for (int t = 0; t < steps; ++t) {
    std::vector<std::byte> part = io::voxelBuffer(static_cast<std::size_t>(box.voxels()) * voxelBytes);
    std::byte* dst = part.data();
    for (int z = box.lo.z; z < box.hi.z; ++z)
      for (int y = box.lo.y; y < box.hi.y; ++y) {
        moveTo(t * step + z * slice + y * row + static_cast<std::uint64_t>(box.lo.x) * voxelBytes);
        if (source.read(dst, keptRow) != keptRow)
          throw std::runtime_error(path.string() + ": the voxels ended inside the part to read (did the file change?)");
        at += keptRow;
        dst += keptRow;
      }
    out.push_back(std::move(part));
  }
  return out;
}

}  // namespace voxflow
