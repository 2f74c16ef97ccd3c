#include "medical_io/raw_file_reader.h"

#include <stdexcept>

#include "voxflow/io/input_file.h"
#include "voxflow/io/raw_reader.h"

namespace voxflow {

std::filesystem::path rawSidecarOf(const std::filesystem::path& raw) {
  return raw.parent_path() / (raw.filename().string() + ".json");
}

RawVolumeFile rawFileFor(const std::filesystem::path& path) {
  io::requireRegularFile(path);
  std::string ext = path.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".json") return readRawDescriptionFile(path);
  const auto sidecar = rawSidecarOf(path);
  std::error_code ec;
  if (!std::filesystem::exists(sidecar, ec)) {
    throw std::runtime_error(path.string() + ": a raw file needs a description next to it: write " +
                             sidecar.filename().string() + " ({\"format\": \"voxflow-raw\", \"file\": \"" +
                             path.filename().string() +
                             "\", \"dimensions\": [x, y, z], \"voxel_type\": \"int16\", ...})");
  }
  io::requireRegularFile(sidecar);
  RawVolumeFile file = readRawDescriptionFile(sidecar);
  file.dataFile = path;  // opened by its own name: that is the data
  return file;
}

nlohmann::json describeRaw(const RawVolumeFile& raw) {
  const RawVolumeDescription& d = raw.description;
  nlohmann::json j;
  j["format"] = "raw";
  j["compressed"] = false;
  j["data_file"] = raw.dataFile.string();
  j["dimensions"] = {d.dims.x, d.dims.y, d.dims.z};
  j["timesteps"] = d.timesteps;
  j["spacing"] = {d.spacing.x, d.spacing.y, d.spacing.z};
  j["voxel_type"] = voxelTypeName(d.voxelType);
  j["stored_type"] = voxelTypeName(d.voxelType);
  j["big_endian"] = d.bigEndian;
  j["header_offset"] = d.headerOffset;
  nlohmann::json times = nlohmann::json::array();
  for (int t = 0; t < d.timesteps; ++t) times.push_back(static_cast<double>(t));
  j["times"] = times;
  return j;
}

const VolumeReaderInfo& RawFileReader::info() const {
  static const VolumeReaderInfo kInfo{
      "raw", {".json", ".raw"},
      "raw voxels (uint8, int16, uint16, float32, uint32; either byte order; header offset; time steps) described by "
      "a voxflow-raw JSON file, or a .raw with FILE.raw.json next to it",
      false};
  return kInfo;
}

nlohmann::json RawFileReader::describe(const std::filesystem::path& path, const VolumeReadOptions&) const {
  return describeRaw(rawFileFor(path));
}

VolumeSequence RawFileReader::read(const std::filesystem::path& path, const VolumeReadOptions& options) const {
  const RawVolumeFile raw = rawFileFor(path);
  return readRawVolume(raw.dataFile, raw.description, options);
}

}  // namespace voxflow
