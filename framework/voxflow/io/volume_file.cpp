#include "voxflow/io/volume_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <optional>
#include <stdexcept>

#include "voxflow/io/nifti_reader.h"
#include "voxflow/io/raw_description_json.h"
#include "voxflow/io/raw_reader.h"

namespace voxflow {
namespace {

enum class Format { Nifti, RawDescription, RawWithSidecar };

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::optional<Format> formatOf(const std::filesystem::path& path) {
  const std::string name = lower(path.filename().string());
  if (endsWith(name, ".nii") || endsWith(name, ".nii.gz")) return Format::Nifti;
  if (endsWith(name, ".json")) return Format::RawDescription;
  if (endsWith(name, ".raw") || endsWith(name, ".dat")) return Format::RawWithSidecar;
  return std::nullopt;
}

std::filesystem::path sidecarOf(const std::filesystem::path& raw) {
  return raw.parent_path() / (raw.filename().string() + ".json");
}

RawVolumeFile rawFileFor(const std::filesystem::path& path, Format format) {
  if (format == Format::RawDescription) return readRawDescriptionFile(path);
  const auto sidecar = sidecarOf(path);
  std::error_code ec;
  if (!std::filesystem::exists(sidecar, ec)) {
    throw std::runtime_error(path.string() + ": a raw file needs a description next to it: write " +
                             sidecar.filename().string() +
                             " ({\"format\": \"voxflow-raw\", \"file\": \"" + path.filename().string() +
                             "\", \"dimensions\": [x, y, z], \"voxel_type\": \"int16\", ...})");
  }
  RawVolumeFile file = readRawDescriptionFile(sidecar);
  file.dataFile = path;  // opened by its own name: that is the data
  return file;
}

Format checkedFormat(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error(path.string() + ": file not found");
  const auto format = formatOf(path);
  if (!format) {
    const std::string ext = path.has_extension() ? "'" + path.extension().string() + "'" : "(none)";
    throw std::runtime_error(path.string() + ": unknown volume file extension " + ext + "; supported: " +
                             supportedVolumeFileExtensions());
  }
  return *format;
}

// Spacing is float; printing it as a double shows 0.9570311903953552. The
// shortest decimal that reads back as the same float is what the file said.
double tidy(float f) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, f).ptr;
  double d = f;
  std::from_chars(text, end, d);
  return d;
}

}  // namespace

std::string supportedVolumeFileExtensions() {
  return ".nii, .nii.gz (NIfTI-1), .json (voxflow-raw description), .raw/.dat (with a FILE.json description)";
}

VolumeSequence loadVolumeFile(const std::filesystem::path& path) {
  const Format format = checkedFormat(path);
  if (format == Format::Nifti) return readNifti(path);
  const RawVolumeFile raw = rawFileFor(path, format);
  return readRawVolume(raw.dataFile, raw.description);
}

nlohmann::json describeVolumeFile(const std::filesystem::path& path) {
  const Format format = checkedFormat(path);
  nlohmann::json j;
  j["file"] = path.string();
  std::optional<VolumeSequence> seq;
  if (format == Format::Nifti) {
    const NiftiHeaderInfo header = readNiftiHeader(path);
    seq.emplace(readNifti(path));
    j["format"] = "nifti-1";
    j["compressed"] = header.compressed;
    j["stored_type"] = header.storedType;
    if (header.scaled) j["scaling"] = {{"slope", header.sclSlope}, {"inter", header.sclInter}};
    if (!header.description.empty()) j["description"] = header.description;
  } else {
    const RawVolumeFile raw = rawFileFor(path, format);
    seq.emplace(readRawVolume(raw.dataFile, raw.description));
    j["format"] = "raw";
    j["compressed"] = false;
    j["data_file"] = raw.dataFile.string();
    j["stored_type"] = voxelTypeName(raw.description.voxelType);
    j["big_endian"] = raw.description.bigEndian;
    j["header_offset"] = raw.description.headerOffset;
  }
  const Volume& first = *seq->step(0);
  const glm::ivec3 d = first.dimensions();
  const glm::vec3 s = first.spacing();
  const glm::vec3 e = first.worldExtent();
  j["dimensions"] = {d.x, d.y, d.z};
  j["timesteps"] = seq->size();
  j["spacing"] = {tidy(s.x), tidy(s.y), tidy(s.z)};
  j["world_extent"] = {tidy(e.x), tidy(e.y), tidy(e.z)};
  j["voxel_type"] = voxelTypeName(first.voxelType());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  nlohmann::json times = nlohmann::json::array();
  for (std::size_t i = 0; i < seq->size(); ++i) {
    lo = std::min(lo, seq->step(i)->valueRange().x);
    hi = std::max(hi, seq->step(i)->valueRange().y);
    times.push_back(seq->time(i));
  }
  if (first.voxelType() == VoxelType::Float32) {
    j["min"] = lo;
    j["max"] = hi;
  } else {
    j["min"] = static_cast<long long>(lo);
    j["max"] = static_cast<long long>(hi);
  }
  j["times"] = times;
  return j;
}

}  // namespace voxflow
