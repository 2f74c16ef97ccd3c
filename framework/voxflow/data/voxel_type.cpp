#include "voxflow/data/voxel_type.h"

namespace voxflow {

std::string_view voxelTypeName(VoxelType t) {
  switch (t) {
    case VoxelType::UInt8: return "uint8";
    case VoxelType::Int16: return "int16";
    case VoxelType::UInt16: return "uint16";
    case VoxelType::Float32: return "float32";
    case VoxelType::UInt32: return "uint32";
  }
  return "unknown";
}

std::optional<VoxelType> voxelTypeFromName(std::string_view name) {
  for (VoxelType t : {VoxelType::UInt8, VoxelType::Int16, VoxelType::UInt16, VoxelType::Float32, VoxelType::UInt32}) {
    if (voxelTypeName(t) == name) return t;
  }
  return std::nullopt;
}

}  // namespace voxflow
