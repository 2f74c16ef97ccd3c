#include "medical_io/voreen_dat_reader.h"

#include <cctype>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "voxflow/io/header_lines.h"
#include "medical_io/raw_file_reader.h"
#include "voxflow/io/referenced_file.h"
#include "voxflow/io/size_limits.h"
#include "voxflow/io/regular_file.h"

namespace voxflow {
namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool hasSidecar(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::exists(rawSidecarOf(path), ec);
}

}  // namespace

VoreenDatHeader readVoreenDatHeader(const std::filesystem::path& path) {
  const auto fail = [&](const std::string& what) { throw std::runtime_error(path.string() + ": " + what); };
  // A .dat is only its header: read whole, bounded (10,000 lines of 64 kB at most).
  InputFile file(path, "Voreen .dat header", std::uint64_t(16) << 20);
  std::istream& in = file.stream();
  VoreenDatHeader h;
  RawVolumeDescription& d = h.description;
  bool haveResolution = false;
  std::string line;
  std::size_t lines = 0;
  while (io::readHeaderLine(in, line, path, lines)) {
    if (lines > 10000) fail("more than 10000 header lines: not a Voreen .dat file");
    if (trim(line).empty()) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) fail("line " + std::to_string(lines) + " is not \"Key: value\" (not a Voreen .dat file?)");
    const std::string key = trim(line.substr(0, colon));
    const std::string value = trim(line.substr(colon + 1));
    std::istringstream v(value);
    if (key == "ObjectFileName") {
      if (value.empty()) fail("ObjectFileName is empty");
      h.dataFiles.push_back(io::referencedFile(path, value, "ObjectFileName"));
    } else if (key == "TimeStep") {
      double t = 0;
      if (!(v >> t) || !std::isfinite(t)) fail("TimeStep '" + value + "' is not a number");
      if (h.dataFiles.empty()) fail("TimeStep before any ObjectFileName");
      d.times.resize(h.dataFiles.size(), 0.0);
      d.times.back() = t;
    } else if (key == "Resolution") {
      long long x = 0, y = 0, z = 0;
      if (!(v >> x >> y >> z) || x < 1 || y < 1 || z < 1 || x > 2147483647 || y > 2147483647 || z > 2147483647)
        fail("Resolution '" + value + "' must be 3 positive integers up to 2147483647");
      d.dims = {static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)};
      haveResolution = true;
    } else if (key == "SliceThickness") {
      double x = 0, y = 0, z = 0;
      if (!(v >> x >> y >> z) || !(x > 0 && y > 0 && z > 0 && x < 1e30 && y < 1e30 && z < 1e30))
        fail("SliceThickness '" + value + "' must be 3 positive finite numbers");
      d.spacing = {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
    } else if (key == "Format") {
      h.format = upper(value);
      const std::map<std::string, VoxelType> types{{"UCHAR", VoxelType::UInt8}, {"USHORT", VoxelType::UInt16},
                                                   {"SHORT", VoxelType::Int16}, {"FLOAT", VoxelType::Float32}};
      const auto t = types.find(h.format);
      if (t == types.end()) fail("Format '" + value + "' is not read; supported: UCHAR, USHORT, SHORT, FLOAT");
      d.voxelType = t->second;
    } else if (key == "ObjectModel") {
      if (upper(value) != "I") fail("ObjectModel '" + value + "' (colour) is not read; only I (intensity)");
    } else if (key == "ByteOrder") {
      const std::string o = upper(value);
      if (o == "BIG" || o == "BIG-ENDIAN" || o == "BIGENDIAN") d.bigEndian = true;
      else if (o == "LITTLE" || o == "LITTLE-ENDIAN" || o == "LITTLEENDIAN") d.bigEndian = false;
      else fail("ByteOrder '" + value + "' must be little or big");
    }
  }
  if (h.dataFiles.empty()) fail("no ObjectFileName line: not a Voreen .dat file");
  if (!haveResolution) fail("no Resolution line");
  if (h.format.empty()) fail("no Format line");
  if (!d.times.empty()) d.times.resize(h.dataFiles.size(), 0.0);
  return h;
}

const VolumeReaderInfo& VoreenDatReader::info() const {
  static const VolumeReaderInfo kInfo{
      "voreen-dat", {".dat"},
      "Voreen .dat + raw (ObjectFileName, Resolution, SliceThickness, Format, ObjectModel I, TimeStep); "
      "a .dat with a FILE.dat.json is voxflow-raw",
      false};
  return kInfo;
}

bool VoreenDatReader::recognizes(std::span<const unsigned char> head) const {
  const std::string text(reinterpret_cast<const char*>(head.data()), head.size());
  return text.rfind("ObjectFileName:", 0) == 0;
}

nlohmann::json VoreenDatReader::describe(const std::filesystem::path& path, const VolumeReadOptions&) const {
  if (hasSidecar(path)) return describeRaw(rawFileFor(path));
  const VoreenDatHeader h = readVoreenDatHeader(path);
  const RawVolumeDescription& d = h.description;
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : h.dataFiles) files.push_back(f.string());
  nlohmann::json times = nlohmann::json::array();
  for (std::size_t t = 0; t < h.dataFiles.size(); ++t) times.push_back(t < d.times.size() ? d.times[t] : double(t));
  return {{"format", "voreen-dat"}, {"compressed", false}, {"data_files", files},
          {"dimensions", {d.dims.x, d.dims.y, d.dims.z}}, {"timesteps", h.dataFiles.size()},
          {"spacing", {d.spacing.x, d.spacing.y, d.spacing.z}}, {"voxel_type", voxelTypeName(d.voxelType)},
          {"stored_type", h.format}, {"big_endian", d.bigEndian}, {"times", times}};
}

VolumeSequence VoreenDatReader::read(const std::filesystem::path& path, const VolumeReadOptions& options) const {
  if (hasSidecar(path)) {
    const RawVolumeFile raw = rawFileFor(path);
    return readRawVolume(raw.dataFile, raw.description, options);
  }
  const VoreenDatHeader h = readVoreenDatHeader(path);
  // One budget for the whole load, not one per step: 400 ObjectFileName
  // lines naming one small raw file each pass a per-step check.
  const auto total = io::checkedProduct({static_cast<std::uint64_t>(h.description.dims.x),
                                         static_cast<std::uint64_t>(h.description.dims.y),
                                         static_cast<std::uint64_t>(h.description.dims.z),
                                         voxelSize(h.description.voxelType), h.dataFiles.size()});
  if (!total) throw std::runtime_error(path.string() + ": its time steps describe more than 2^64 bytes");
  io::checkAllocation(path, *total, std::to_string(h.dataFiles.size()) + " time steps");
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  RawVolumeDescription one = h.description;
  one.times.clear();
  VolumeReadOptions keep = options;
  keep.centred = false;  // placed below, once the steps are together
  keep.part = nullptr;   // one file per step: read whole (the rank keeps its brick)
  for (std::size_t t = 0; t < h.dataFiles.size(); ++t) {
    options.report(static_cast<float>(t) / static_cast<float>(h.dataFiles.size()), "reading " + h.dataFiles[t].filename().string());
    const VolumeSequence s = readRawVolume(h.dataFiles[t], one, keep);
    // Every step was read with one description: they share the grid.
    steps.push_back(std::const_pointer_cast<Volume>(s.step(0)));
    times.push_back(t < h.description.times.size() ? h.description.times[t] : static_cast<double>(t));
  }
  applyReadOptions(path, steps, options);
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

}  // namespace voxflow
