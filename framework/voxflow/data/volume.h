#pragma once
// A scalar volume on a regular grid: the data that flows through volume ports.
//
// A Volume is immutable once it is on a port (ports carry
// std::shared_ptr<const Volume>). Its GPU copy is not part of it: the GL layer
// keeps one texture per live Volume (gl::VolumeTextures), so a volume is
// uploaded once and stays resident while anyone holds it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/voxel_type.h"

namespace voxflow {

class Volume {
 public:
  // `voxels` holds dims.x*dims.y*dims.z values of `type`, x fastest, in the
  // machine's byte order. Throws std::invalid_argument when the size does not
  // match. The value range is computed here unless given.
  Volume(glm::ivec3 dims, VoxelType type, std::vector<std::byte> voxels,
         glm::vec3 spacing = glm::vec3(1.0f));

  glm::ivec3 dimensions() const { return dims_; }
  VoxelType voxelType() const { return type_; }
  glm::vec3 spacing() const { return spacing_; }  // world units (mm) per voxel
  std::size_t voxelCount() const;
  std::span<const std::byte> bytes() const { return voxels_; }

  // The smallest and largest value actually stored.
  glm::dvec2 valueRange() const { return range_; }
  // The range that maps onto [0,1] for transfer functions: valueRange()
  // unless set. The steps of a time series share one (see
  // VolumeSequence::withSharedDataRange), so one transfer function means the
  // same tissue at every step and differences between steps are real.
  glm::dvec2 dataRange() const { return dataRange_; }
  // Throws std::invalid_argument for a range that is not finite or runs
  // backwards (volume_checks.h).
  void setDataRange(glm::dvec2 range);
  double valueAt(int x, int y, int z) const;
  // valueAt mapped to [0,1] by dataRange(): what a transfer function sees.
  float normalizedAt(int x, int y, int z) const;

  // Model space is the unit cube [0,1]^3 over the grid's extent (voxel
  // centres at (i+0.5)/dims). modelToWorld scales it to the physical size
  // (dims*spacing) and places it: by default centred at the origin.
  glm::mat4 modelToWorld() const { return modelToWorld_; }
  // Throws std::invalid_argument for a matrix that places nothing that can
  // be shown (volume_checks.h): every producer passes this one check.
  void setModelToWorld(const glm::mat4& m);
  glm::vec3 worldExtent() const { return glm::vec3(dims_) * spacing_; }

 private:
  glm::ivec3 dims_;
  VoxelType type_;
  std::vector<std::byte> voxels_;
  glm::vec3 spacing_;
  glm::dvec2 range_{0.0, 0.0};
  glm::dvec2 dataRange_{0.0, 0.0};
  glm::mat4 modelToWorld_{1.0f};
};

}  // namespace voxflow
