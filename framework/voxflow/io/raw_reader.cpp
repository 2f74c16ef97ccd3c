#include "voxflow/io/raw_reader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "voxflow/io/byte_count.h"
#include "voxflow/io/byte_order.h"
#include "voxflow/io/input_file.h"
#include "voxflow/io/regular_file.h"
#include "voxflow/io/model_to_world.h"
#include "voxflow/io/size_limits.h"
#include "voxflow/io/voxel_buffer.h"

namespace voxflow {

namespace {

void placeSteps(const std::filesystem::path& path, const std::vector<std::shared_ptr<Volume>>& steps,
                const RawVolumeDescription& d, const VolumeReadOptions& options) {
  if (d.indexToWorld) {
    const glm::mat4 m(indexToModelToWorld(*d.indexToWorld, d.dims));
    for (const auto& v : steps) v->setModelToWorld(m);
  }
  applyReadOptions(path, steps, options);
}

// Only options.part's box of every step (part_read.h), from `in` standing
// at the first voxel of a file whose size was checked.
VolumeSequence readRawPart(const std::filesystem::path& path, const RawVolumeDescription& d, std::istream& in,
                           const VolumeReadOptions& options) {
  const VoxelBox box = options.part->box(d.dims);
  const std::size_t size = voxelSize(d.voxelType);
  io::checkAllocation(path, static_cast<std::uint64_t>(box.voxels()) * size * static_cast<std::uint64_t>(d.timesteps),
                      "the part of the raw volume to read");
  auto parts = readBoxOfSteps(path, sequentialBytes(in), d.dims, size, d.timesteps, box);
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  for (int t = 0; t < d.timesteps; ++t) {
    if (io::needsSwap(d.bigEndian)) io::swapBytesInPlace(parts[t], size);
    steps.push_back(std::make_shared<Volume>(box.size(), d.voxelType, std::move(parts[t]), d.spacing));
    times.push_back(t < static_cast<int>(d.times.size()) ? d.times[t] : t);
  }
  const glm::mat4 whole = d.indexToWorld ? glm::mat4(indexToModelToWorld(*d.indexToWorld, d.dims))
                                         : defaultModelToWorld(d.dims, d.spacing);
  options.part->place(steps, d.dims, box, whole, options.centred);
  applyReadOptions(path, steps, options);
  VolumeSequence sequence = VolumeSequence::withSharedDataRange(steps, std::move(times));
  options.part->agreeOnRange(steps);
  return sequence;
}

}  // namespace

VolumeSequence rawVolumeFromBytes(const std::filesystem::path& path, const RawVolumeDescription& d,
                                  std::vector<std::byte> bytes, const VolumeReadOptions& options) {
  const std::size_t stepBytes = static_cast<std::size_t>(d.dims.x) * d.dims.y * d.dims.z * voxelSize(d.voxelType);
  if (bytes.size() != stepBytes * static_cast<std::size_t>(d.timesteps)) {
    throw std::runtime_error(path.string() + ": holds " + std::to_string(bytes.size()) + " bytes of voxels, " +
                             std::to_string(stepBytes * d.timesteps) + " expected");
  }
  if (io::needsSwap(d.bigEndian)) io::swapBytesInPlace(bytes, voxelSize(d.voxelType));
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  for (int t = 0; t < d.timesteps; ++t) {
    std::vector<std::byte> voxels;
    if (d.timesteps == 1) {
      voxels = std::move(bytes);
    } else {
      voxels.assign(bytes.begin() + static_cast<std::ptrdiff_t>(t * stepBytes),
                    bytes.begin() + static_cast<std::ptrdiff_t>((t + 1) * stepBytes));
    }
    steps.push_back(std::make_shared<Volume>(d.dims, d.voxelType, std::move(voxels), d.spacing));
    times.push_back(t < static_cast<int>(d.times.size()) ? d.times[t] : t);
  }
  placeSteps(path, steps, d, options);
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

VolumeSequence readRawVolume(const std::filesystem::path& path, const RawVolumeDescription& d,
                             const VolumeReadOptions& options) {
  const std::string shape = std::to_string(d.dims.x) + "x" + std::to_string(d.dims.y) + "x" +
                            std::to_string(d.dims.z) +
                            (d.timesteps > 1 ? "x" + std::to_string(d.timesteps) : std::string());
  if (d.dims.x <= 0 || d.dims.y <= 0 || d.dims.z <= 0 || d.timesteps <= 0) {
    throw std::invalid_argument(path.string() + ": raw description " + shape + " must be positive");
  }
  // Checked arithmetic: a description is a claim, and 2^64 wraps silently.
  const auto stepBytesChecked =
      io::checkedProduct({static_cast<std::uint64_t>(d.dims.x), static_cast<std::uint64_t>(d.dims.y),
                          static_cast<std::uint64_t>(d.dims.z), voxelSize(d.voxelType)});
  const auto dataBytes =
      stepBytesChecked ? io::checkedProduct({*stepBytesChecked, static_cast<std::uint64_t>(d.timesteps)}) : std::nullopt;
  const auto neededChecked = dataBytes ? io::checkedSum(d.headerOffset, *dataBytes) : std::nullopt;
  if (!neededChecked) {
    throw std::runtime_error(path.string() + ": raw description " + shape + " " +
                             std::string(voxelTypeName(d.voxelType)) + " from byte " + std::to_string(d.headerOffset) +
                             " describes more than 2^64 bytes; no file holds that");
  }
  const std::uint64_t stepBytes = *stepBytesChecked;
  const std::uint64_t needed = *neededChecked;

  // The descriptor that was checked is the one read (regular_file.h).
  InputFile file(path, "raw data file");
  const std::uint64_t fileSize = file.size();
  if (fileSize < needed) {
    throw std::runtime_error(
        path.string() + ": description says " + shape + " " + std::string(voxelTypeName(d.voxelType)) +
        " from byte " + std::to_string(d.headerOffset) + " (" + std::to_string(needed) + " bytes, " +
        io::formatByteCount(needed) + ") but the file has only " + std::to_string(fileSize) + " bytes (" +
        io::formatByteCount(fileSize) + ")");
  }

  std::istream& in = file.stream();
  in.seekg(static_cast<std::streamoff>(d.headerOffset));
  if (options.part) return readRawPart(path, d, in, options);
  io::checkAllocation(path, *dataBytes, "raw description " + shape + " " + std::string(voxelTypeName(d.voxelType)));
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  const bool swap = io::needsSwap(d.bigEndian);
  for (int t = 0; t < d.timesteps; ++t) {
    std::vector<std::byte> voxels = io::voxelBuffer(stepBytes);
    in.read(reinterpret_cast<char*>(voxels.data()), static_cast<std::streamsize>(stepBytes));
    if (!in) {
      throw std::runtime_error(path.string() + ": read error in step " + std::to_string(t) +
                               " (the file changed while reading?)");
    }
    if (swap) io::swapBytesInPlace(voxels, voxelSize(d.voxelType));
    steps.push_back(std::make_shared<Volume>(d.dims, d.voxelType, std::move(voxels), d.spacing));
    times.push_back(t < static_cast<int>(d.times.size()) ? d.times[t] : t);
  }
  placeSteps(path, steps, d, options);
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

}  // namespace voxflow
