#pragma once
// The scalar types a voxel can have, with their sizes and names. UInt32 is
// for label maps whose values go beyond 16 bits (a label's value is its
// name, so it is never narrowed into float); intensities come as the 16-bit
// types or float32.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace voxflow {

enum class VoxelType { UInt8, Int16, UInt16, Float32, UInt32 };

constexpr std::size_t voxelSize(VoxelType t) {
  switch (t) {
    case VoxelType::UInt8: return 1;
    case VoxelType::Int16: return 2;
    case VoxelType::UInt16: return 2;
    case VoxelType::Float32: return 4;
    case VoxelType::UInt32: return 4;
  }
  return 0;
}

// The largest whole value a voxel of `t` holds: the largest label value a
// label map of that type can carry (0 for float32, which holds no labels).
constexpr std::uint32_t largestWholeValue(VoxelType t) {
  switch (t) {
    case VoxelType::UInt8: return 255u;
    case VoxelType::Int16: return 32767u;
    case VoxelType::UInt16: return 65535u;
    case VoxelType::UInt32: return 4294967295u;
    case VoxelType::Float32: return 0u;
  }
  return 0u;
}

// "uint8", "int16", "uint16", "float32", "uint32": the names used in JSON and the CLI.
std::string_view voxelTypeName(VoxelType t);
std::optional<VoxelType> voxelTypeFromName(std::string_view name);

}  // namespace voxflow
