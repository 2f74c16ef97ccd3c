#pragma once
// The voxels of an NRRD file: read from where the header says (attached or
// detached, raw or gzip, after `line skip` lines and `byte skip` bytes) and
// made into a type a Volume holds.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "medical_io/nrrd/nrrd_header.h"
#include "voxflow/data/voxel_box.h"
#include "voxflow/data/voxel_type.h"

namespace voxflow {

// The stored values in `parts` buffers of equal size, in file order (the
// time steps of a 4D file; one part otherwise), each in the machine's byte
// order. Every size is checked against the file before it is allocated, and
// a gzip buffer grows only as its data arrives. Throws std::runtime_error
// naming `headerPath` when the data is shorter than the header says.
//
// With `part`: only its box of each part (part_read.h), for a file of one
// value per voxel of a grid of `part->dims`; the file's size is still
// checked against the whole.
struct NrrdPart {
  glm::ivec3 dims{0};
  VoxelBox box;
};
std::vector<std::vector<std::byte>> readNrrdVoxels(const std::filesystem::path& headerPath, const NrrdHeader& h,
                                                   std::size_t parts, const NrrdPart* part = nullptr);

// Converts the stored values in place and returns their type: uint8, int16,
// uint16 and float as they are; int8 to int16 (exact); int32, uint32, int64,
// uint64 to uint16 or int16 when every value of every part fits, else to
// uint32 when every value is 0..2^32-1 (else a std::runtime_error saying the
// range: no float, which would change large integers); double to float32 (an error for a finite value float cannot
// hold, as the NIfTI reader does).
VoxelType convertNrrdVoxels(const std::filesystem::path& headerPath, const NrrdHeader& h,
                            std::vector<std::vector<std::byte>>& parts);

// "128x128x34 uint8": the header's sizes and type, for messages.
std::string nrrdShapeText(const NrrdHeader& h);

}  // namespace voxflow
