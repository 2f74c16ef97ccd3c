#pragma once
// A label map's voxels as label values: the one place in the labels module
// that knows how each integer voxel type stores a label (uint8, int16,
// uint16, uint32) and how a map's layers interleave (one channel each,
// label_table.h). LabelStatistics, LabelToMesh and the LabelRenderer's
// CPU-side tables read the voxels through it.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "voxflow/data/volume.h"

namespace voxflow {

// Where an int16 label map holds a negative value: no label (LabelTable
// values are unsigned).
inline constexpr std::uint32_t kNoLabel = std::numeric_limits<std::uint32_t>::max();

namespace label_voxels_detail {

template <class T, class F>
void forEachStored(const Volume& volume, int layer, F& f) {
  const glm::ivec3 n = volume.dimensions();
  const std::size_t stride = static_cast<std::size_t>(volume.channels()) * sizeof(T);
  const std::byte* p = volume.bytes().data() + static_cast<std::size_t>(layer) * sizeof(T);
  for (int z = 0; z < n.z; ++z)
    for (int y = 0; y < n.y; ++y)
      for (int x = 0; x < n.x; ++x, p += stride) {
        T v;
        std::memcpy(&v, p, sizeof(T));
        if constexpr (std::is_signed_v<T>) f(x, y, z, v < 0 ? kNoLabel : static_cast<std::uint32_t>(v));
        else f(x, y, z, static_cast<std::uint32_t>(v));
      }
}

}  // namespace label_voxels_detail

// Calls f(x, y, z, value) for every voxel of `layer` (a channel of the
// map), x fastest; value is kNoLabel where the voxel holds none. Throws
// std::invalid_argument for a float volume, which holds no labels.
template <class F>
void forEachLabelVoxel(const Volume& volume, int layer, F&& f) {
  using label_voxels_detail::forEachStored;
  switch (volume.voxelType()) {
    case VoxelType::UInt8: forEachStored<std::uint8_t>(volume, layer, f); return;
    case VoxelType::Int16: forEachStored<std::int16_t>(volume, layer, f); return;
    case VoxelType::UInt16: forEachStored<std::uint16_t>(volume, layer, f); return;
    case VoxelType::UInt32: forEachStored<std::uint32_t>(volume, layer, f); return;
    case VoxelType::Float32: break;
  }
  throw std::invalid_argument("a float32 volume holds no labels");
}

// The values of `layer`, x fastest (kNoLabel where there is none).
inline std::vector<std::uint32_t> labelValuesOfLayer(const Volume& volume, int layer) {
  std::vector<std::uint32_t> out;
  out.reserve(volume.voxelCount());
  forEachLabelVoxel(volume, layer, [&](int, int, int, std::uint32_t v) { out.push_back(v); });
  return out;
}

}  // namespace voxflow
