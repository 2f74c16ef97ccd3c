#pragma once
// Reading only a part of a volume: the brick a sort-last rank renders and
// its ghost layers (`voxflow render --distributed`), so that a rank's memory
// holds its box and not the whole volume.
//
// The rank's VolumeSource passes a PartRead in VolumeReadOptions::part. A
// reader that can read a part (NRRD raw and gzip; the raw reader behind
// .raw + .json, MetaImage .mhd and Voreen .dat) asks it for the box once it
// knows the grid (box()), reads only that box of every step, and calls
// place() and then, once the sequence is made, agreeOnRange(). A reader that
// cannot (DICOM, NIfTI, compressed MetaImage; NRRD types whose stored type
// depends on every value; multi-channel data and segmentations) ignores it
// and reads the whole; the rank then cuts its box out (sortlast::cropBox).
// read() says which happened.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/voxel_box.h"

namespace voxflow {

class Volume;

// Where a box of a whole grid lies: the whole's model-to-world composed with
// the map of the box's unit cube onto the voxels it covers in the whole's.
glm::mat4 boxModelToWorld(const glm::mat4& wholeModelToWorld, glm::ivec3 wholeDims, const VoxelBox& box);

class PartRead {
 public:
  // The box to keep of a grid of `wholeDims` voxels.
  using BoxOf = std::function<VoxelBox(glm::ivec3 wholeDims)>;
  // The data range of the whole from a part's value range. A part's range is
  // not the whole's, and a transfer function must mean the same on every
  // rank: over MPI this is the minimum and maximum across the ranks, whose
  // boxes cover the whole.
  using WholeRange = std::function<glm::dvec2(glm::dvec2 partRange)>;
  PartRead(BoxOf boxOf, WholeRange wholeRange);

  // For a reader: the box to read of a grid of `wholeDims`. Throws
  // std::logic_error when BoxOf answers a box that is not inside the grid.
  VoxelBox box(glm::ivec3 wholeDims) const;
  // For a reader, once it has read `box` of each step: places each step
  // where the box lies in the whole (moved as the whole is when `centred`,
  // VolumeReadOptions::centred) and records the read. applyReadOptions then
  // leaves the placement alone.
  void place(const std::vector<std::shared_ptr<Volume>>& steps, glm::ivec3 wholeDims, const VoxelBox& box,
             const glm::mat4& wholeModelToWorld, bool centred);
  // For a reader, after VolumeSequence::withSharedDataRange: sets the steps'
  // shared data range to the whole's (WholeRange). Every process calls it
  // once per read, so a collective WholeRange is safe.
  void agreeOnRange(const std::vector<std::shared_ptr<Volume>>& steps) const;

  struct Read {
    glm::ivec3 wholeDims{0};
    VoxelBox box;
    glm::mat4 wholeModelToWorld{1.0f};  // as placed (centred or the file's)
  };
  // What a reader read as a part; nullopt while none has (it read the whole).
  const std::optional<Read>& read() const { return read_; }

 private:
  BoxOf boxOf_;
  WholeRange wholeRange_;
  std::optional<Read> read_;
};

// Reads `box` of each of `steps` grids of `dims` voxels (`voxelBytes` each,
// x fastest, the steps one after another) from a sequential source standing
// at the first voxel, skipping what lies outside the box: `skip(n)` and
// `read(dst, n)` return how many bytes they passed or read. Throws
// std::runtime_error naming `path` when the source ends early. Each step's
// buffer holds box.voxels() * voxelBytes bytes, in the file's byte order.
struct SequentialBytes {
  std::function<std::uint64_t(std::uint64_t)> skip;
  std::function<std::size_t(std::byte*, std::size_t)> read;
};
// A seekable stream as such a source (a skip is a seek).
SequentialBytes sequentialBytes(std::istream& in);
std::vector<std::vector<std::byte>> readBoxOfSteps(const std::filesystem::path& path, const SequentialBytes& source,
                                                   glm::ivec3 dims, std::size_t voxelBytes, int steps,
                                                   const VoxelBox& box);

}  // namespace voxflow
