#include "voxflow/io/raw_reader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "voxflow/io/byte_count.h"
#include "voxflow/io/byte_order.h"

namespace voxflow {

VolumeSequence readRawVolume(const std::filesystem::path& path, const RawVolumeDescription& d) {
  const std::string shape = std::to_string(d.dims.x) + "x" + std::to_string(d.dims.y) + "x" +
                            std::to_string(d.dims.z) +
                            (d.timesteps > 1 ? "x" + std::to_string(d.timesteps) : std::string());
  if (d.dims.x <= 0 || d.dims.y <= 0 || d.dims.z <= 0 || d.timesteps <= 0) {
    throw std::invalid_argument(path.string() + ": raw description " + shape + " must be positive");
  }
  const std::uint64_t stepBytes = static_cast<std::uint64_t>(d.dims.x) * d.dims.y * d.dims.z *
                                  voxelSize(d.voxelType);
  const std::uint64_t needed = d.headerOffset + stepBytes * static_cast<std::uint64_t>(d.timesteps);

  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error(path.string() + (std::filesystem::exists(path, ec) ? ": not a regular file"
                                                                                : ": file not found"));
  }
  const std::uint64_t fileSize = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot get its size: " + ec.message());
  if (fileSize < needed) {
    throw std::runtime_error(
        path.string() + ": description says " + shape + " " + std::string(voxelTypeName(d.voxelType)) +
        " from byte " + std::to_string(d.headerOffset) + " (" + std::to_string(needed) + " bytes, " +
        io::formatByteCount(needed) + ") but the file has only " + std::to_string(fileSize) + " bytes (" +
        io::formatByteCount(fileSize) + ")");
  }

  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open: " + std::strerror(errno));
  in.seekg(static_cast<std::streamoff>(d.headerOffset));
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  const bool swap = io::needsSwap(d.bigEndian);
  for (int t = 0; t < d.timesteps; ++t) {
    std::vector<std::byte> voxels(stepBytes);
    in.read(reinterpret_cast<char*>(voxels.data()), static_cast<std::streamsize>(stepBytes));
    if (!in) {
      throw std::runtime_error(path.string() + ": read error in step " + std::to_string(t) +
                               " (the file changed while reading?)");
    }
    if (swap) io::swapBytesInPlace(voxels, voxelSize(d.voxelType));
    steps.push_back(std::make_shared<Volume>(d.dims, d.voxelType, std::move(voxels), d.spacing));
    times.push_back(t);
  }
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

}  // namespace voxflow
