#pragma once
// A volume on a regular grid: the data that flows through volume ports. Most
// are scalar (one channel); a colour DICOM has three channels and a
// multi-contrast series up to kMaxChannels, stored interleaved (the channels
// of one voxel side by side). A volume that carries a LabelTable is a label
// map (label_table.h): its values are categories and are never interpolated.
//
// A Volume is immutable once it is on a port (ports carry
// std::shared_ptr<const Volume>). Its GPU copy is not part of it: the GL layer
// keeps one texture per live Volume (gl::VolumeTextures), so a volume is
// uploaded once and stays resident while anyone holds it.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/label_table.h"
#include "voxflow/data/voxel_type.h"

namespace voxflow {

class Volume {
 public:
  // `voxels` holds dims.x*dims.y*dims.z values of `type`, x fastest, in the
  // machine's byte order. Throws std::invalid_argument when the size does not
  // match. The value range is computed here unless given.
  Volume(glm::ivec3 dims, VoxelType type, std::vector<std::byte> voxels,
         glm::vec3 spacing = glm::vec3(1.0f));
  // A volume of `channels` interleaved values per voxel (1..kMaxChannels):
  // `voxels` holds dims.x*dims.y*dims.z*channels values. Each channel's
  // range is computed on its own.
  Volume(glm::ivec3 dims, VoxelType type, int channels, std::vector<std::byte> voxels,
         glm::vec3 spacing = glm::vec3(1.0f));

  static constexpr int kMaxChannels = 8;

  glm::ivec3 dimensions() const { return dims_; }
  VoxelType voxelType() const { return type_; }
  glm::vec3 spacing() const { return spacing_; }  // world units (mm) per voxel
  std::size_t voxelCount() const;
  int channels() const { return channels_; }
  std::span<const std::byte> bytes() const { return voxels_; }

  // The smallest and largest value actually stored (over all channels).
  glm::dvec2 valueRange() const { return range_; }
  // The smallest and largest value of one channel (0..channels()-1).
  glm::dvec2 channelRange(int channel) const { return channelRanges_.at(static_cast<std::size_t>(channel)); }
  // The range that maps onto [0,1] for transfer functions: valueRange()
  // unless set. The steps of a time series share one (see
  // VolumeSequence::withSharedDataRange), so one transfer function means the
  // same tissue at every step and differences between steps are real.
  glm::dvec2 dataRange() const { return dataRange_; }
  // Throws std::invalid_argument for a range that is not finite or runs
  // backwards (volume_checks.h).
  void setDataRange(glm::dvec2 range);
  double valueAt(int x, int y, int z, int channel = 0) const;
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

  // The label table of a label map, or null for intensity data. A label
  // map's channels are its layers (label_table.h): channel l holds the
  // labels of layer l. Throws std::invalid_argument for a float volume, a
  // table naming a value the voxel type cannot hold, or a label in a layer
  // the volume does not have.
  const std::shared_ptr<const LabelTable>& labels() const { return labels_; }
  bool isLabelMap() const { return labels_ != nullptr; }
  void setLabels(std::shared_ptr<const LabelTable> table);
  // The distinct values stored in `channel`, sorted (integer volumes only;
  // a label map's "present" values of that layer, which `voxflow info` lists).
  std::vector<std::uint32_t> distinctValues(int channel = 0) const;

 private:
  glm::ivec3 dims_;
  VoxelType type_;
  std::vector<std::byte> voxels_;
  glm::vec3 spacing_;
  int channels_ = 1;
  glm::dvec2 range_{0.0, 0.0};
  std::vector<glm::dvec2> channelRanges_;
  std::shared_ptr<const LabelTable> labels_;
  glm::dvec2 dataRange_{0.0, 0.0};
  glm::mat4 modelToWorld_{1.0f};
};

}  // namespace voxflow
