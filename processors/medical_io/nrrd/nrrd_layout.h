#pragma once
// What the axes of an NRRD file are (nrrd_reader.h): three spatial axes and,
// in 4D, channels or layers first or time steps last; and where the grid
// lies (the voxel-centre affine in LPS).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "medical_io/nrrd/nrrd_header.h"

namespace voxflow {

struct NrrdLayout {
  glm::ivec3 dims{0};
  glm::vec3 spacing{1.0f};
  int firstAxis = 1;   // size of a non-spatial first axis (channels or segmentation layers), else 1
  bool hasFirstAxis = false;
  int timesteps = 1;   // size of a time axis, else 1
  // 3D Slicer's volume sequences (.seq.nrrd) put the frames on the first
  // axis (kind list, named by the key "axis 0 index type"): the steps are
  // then interleaved voxel by voxel, not one after another.
  bool framesFirst = false;
  std::vector<double> times;
  std::optional<glm::dmat4> indexToLps;  // voxel index (i, j, k) -> LPS mm
  std::string coordinates;               // "LPS", or the file's own space when it has no patient meaning
};

// Classifies the axes and computes the placement. Throws std::runtime_error
// naming `path` for what nrrd_reader.h says is not read. `segmentation`: a
// first non-spatial axis holds layers, of any size (else channels, 1..8).
NrrdLayout nrrdLayout(const std::filesystem::path& path, const NrrdHeader& h, bool segmentation);

}  // namespace voxflow
