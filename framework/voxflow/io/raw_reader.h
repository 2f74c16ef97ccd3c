#pragma once
// Reading headerless ("raw") voxel files from a description given by the
// caller, e.g. the CT head's matrix.dat. The file's size is checked against
// the description first: a file that is too short is a clear error, never a
// volume padded with garbage.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/volume_sequence.h"
#include "voxflow/data/voxel_type.h"
#include "voxflow/io/volume_reader.h"

namespace voxflow {

struct RawVolumeDescription {
  glm::ivec3 dims{0};
  VoxelType voxelType = VoxelType::UInt8;
  glm::vec3 spacing{1.0f};      // mm per voxel
  bool bigEndian = false;       // byte order of the file's voxels
  std::size_t headerOffset = 0; // bytes to skip before the first voxel
  int timesteps = 1;            // steps stored one after another, each x fastest
  std::vector<double> times;    // the steps' times; empty: 0, 1, 2, ...
  // Where voxel (i, j, k) lies (LPS mm), when the format says (MetaImage's
  // Offset and TransformMatrix); otherwise Volume's default placement.
  std::optional<glm::dmat4> indexToWorld;
};

// Reads `timesteps` volumes (times 0, 1, 2, ...). Bytes after the described
// data are ignored. Throws std::invalid_argument for an impossible
// description and std::runtime_error (naming the file, what the description
// asks for and what the file has) when the file cannot supply it.
// The same from bytes already in memory (inflated .zraw data): `bytes` holds
// every step in the file's byte order; the description's offset is ignored.
VolumeSequence rawVolumeFromBytes(const std::filesystem::path& path, const RawVolumeDescription& description,
                                  std::vector<std::byte> bytes, const VolumeReadOptions& options = {});

VolumeSequence readRawVolume(const std::filesystem::path& path, const RawVolumeDescription& description,
                             const VolumeReadOptions& options = {});

}  // namespace voxflow
