#include "medical_io/metaimage_reader.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "voxflow/io/header_lines.h"
#include "voxflow/io/input_file.h"
#include "voxflow/io/referenced_file.h"
#include "voxflow/io/model_to_world.h"
#include "medical_io/raw_file_reader.h"
#include "voxflow/io/size_limits.h"
#include "voxflow/io/zlib_inflate.h"
#include "voxflow/io/regular_file.h"

namespace voxflow {
namespace {

std::string lowerCase(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::vector<double> numbersOf(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(word, &used));
      if (used != word.size()) return {};
    } catch (const std::exception&) {
      return {};
    }
  }
  return v;
}

bool isTrue(const std::string& v) { return lowerCase(v) == "true" || v == "1"; }

}  // namespace

MetaImageHeader readMetaImageHeader(const std::filesystem::path& path) {
  InputFile file(path, "MetaImage header");
  std::istream& in = file.stream();
  const auto fail = [&](const std::string& what) { throw std::runtime_error(path.string() + ": " + what); };
  std::map<std::string, std::string> fields;  // lower-case key -> value
  std::string line;
  std::uint64_t headerBytes = 0;
  std::size_t lineNumber = 0;
  bool ended = false;
  // The header is text up to and including the ElementDataFile line; 64 kB
  // of lines without it is not a MetaImage header.
  while (headerBytes < 65536 && io::readHeaderLine(in, line, path, lineNumber)) {
    headerBytes += line.size() + 1;
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      if (trim(line).empty()) continue;
      fail("line \"" + trim(line).substr(0, 60) + "\" is not \"Key = Value\" (not a MetaImage header?)");
    }
    const std::string key = lowerCase(trim(line.substr(0, eq)));
    fields[key] = trim(line.substr(eq + 1));
    if (key == "elementdatafile") {
      ended = true;
      break;
    }
  }
  if (!ended) fail("no ElementDataFile line: not a MetaImage header");
  const auto get = [&](const std::string& key) -> std::string {
    const auto it = fields.find(key);
    return it == fields.end() ? std::string() : it->second;
  };
  MetaImageHeader h;
  RawVolumeDescription& d = h.description;
  const auto ndims = numbersOf(get("ndims"));
  if (ndims.size() != 1 || (ndims[0] != 3 && ndims[0] != 4)) fail("NDims must be 3 or 4, not '" + get("ndims") + "'");
  const int n = static_cast<int>(ndims[0]);
  const auto dims = numbersOf(get("dimsize"));
  if (static_cast<int>(dims.size()) != n) fail("DimSize must have " + std::to_string(n) + " numbers, not '" + get("dimsize") + "'");
  for (int a = 0; a < n; ++a) {
    if (!(dims[a] >= 1 && dims[a] <= 2147483647.0) || dims[a] != std::floor(dims[a]))
      fail("DimSize '" + get("dimsize") + "' must be positive integers up to 2147483647");
  }
  d.dims = {static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])};
  d.timesteps = n == 4 ? static_cast<int>(dims[3]) : 1;
  auto spacing = numbersOf(get("elementspacing"));
  if (spacing.empty()) spacing = numbersOf(get("elementsize"));
  if (!spacing.empty()) {
    if (static_cast<int>(spacing.size()) < 3) fail("ElementSpacing '" + get("elementspacing") + "' needs 3 numbers");
    for (int a = 0; a < 3; ++a) {
      if (!(spacing[a] > 0.0 && spacing[a] < 1e30)) fail("ElementSpacing '" + get("elementspacing") + "' must be positive and finite");
      d.spacing[a] = static_cast<float>(spacing[a]);
    }
    if (n == 4 && spacing.size() >= 4 && spacing[3] > 0.0)
      for (int t = 0; t < d.timesteps; ++t) d.times.push_back(t * spacing[3]);
  }
  h.elementType = get("elementtype");
  const std::map<std::string, VoxelType> types{{"MET_UCHAR", VoxelType::UInt8},   {"MET_SHORT", VoxelType::Int16},
                                               {"MET_USHORT", VoxelType::UInt16}, {"MET_FLOAT", VoxelType::Float32},
                                               {"MET_UINT", VoxelType::UInt32}};
  const auto type = types.find(h.elementType);
  if (type == types.end()) {
    fail("ElementType '" + h.elementType + "' is not read; supported: MET_UCHAR, MET_SHORT, MET_USHORT, MET_FLOAT, MET_UINT");
  }
  d.voxelType = type->second;
  if (!get("elementnumberofchannels").empty() && numbersOf(get("elementnumberofchannels")) != std::vector<double>{1.0})
    fail("has " + get("elementnumberofchannels") + " channels; only one is read");
  d.bigEndian = isTrue(get("elementbyteordermsb")) || isTrue(get("binarydatabyteordermsb"));
  h.compressed = isTrue(get("compresseddata"));

  std::string origin = get("offset");
  if (origin.empty()) origin = get("position");
  if (origin.empty()) origin = get("origin");
  std::string rotation = get("transformmatrix");
  if (rotation.empty()) rotation = get("rotation");
  if (rotation.empty()) rotation = get("orientation");
  if (!origin.empty() || !rotation.empty()) {
    const auto o = origin.empty() ? std::vector<double>{0, 0, 0} : numbersOf(origin);
    const auto r = rotation.empty() ? std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1} : numbersOf(rotation);
    if (o.size() < 3 || r.size() < 9) fail("Offset needs 3 numbers and TransformMatrix 9");
    for (double v : o)
      if (!(std::fabs(v) <= 1e9)) fail("Offset '" + origin + "' must be finite numbers within 1e9 mm");
    for (double v : r)
      if (!std::isfinite(v)) fail("TransformMatrix '" + rotation + "' must be finite numbers");
    glm::dmat4 m(1.0);
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < 3; ++c) m[a][c] = r[3 * a + c] * d.spacing[a];
      m[3][a] = o[a];
    }
    if (std::fabs(glm::determinant(glm::dmat3(m))) > 0.0) d.indexToWorld = m;
  }

  const std::string dataFile = get("elementdatafile");
  if (lowerCase(dataFile) == "local") {
    h.dataFile = path;
    d.headerOffset = headerBytes;
  } else if (lowerCase(dataFile) == "list" || dataFile.find('%') != std::string::npos || dataFile.find(' ') != std::string::npos) {
    fail("ElementDataFile '" + dataFile + "' (a list of slice files) is not read; write one data file");
  } else {
    h.dataFile = io::referencedFile(path, dataFile, "ElementDataFile");
    d.headerOffset = 0;
  }
  const auto headerSize = numbersOf(get("headersize"));
  if (!get("headersize").empty() &&
      (headerSize.size() != 1 || headerSize[0] != std::floor(headerSize[0]) || headerSize[0] < -1.0 ||
       headerSize[0] > 9.0e15))
    fail("HeaderSize '" + get("headersize") + "' must be -1 or a whole number of bytes up to 9e15");
  if (!headerSize.empty() && headerSize[0] > 0) d.headerOffset += static_cast<std::uint64_t>(headerSize[0]);
  if (!headerSize.empty() && headerSize[0] == -1 && !h.compressed) {
    // -1: the voxels are the last bytes of the data file.
    const std::uint64_t dataSize = io::requireRegularFile(h.dataFile);
    const auto need = io::checkedProduct({static_cast<std::uint64_t>(d.dims.x), static_cast<std::uint64_t>(d.dims.y),
                                          static_cast<std::uint64_t>(d.dims.z), static_cast<std::uint64_t>(d.timesteps),
                                          voxelSize(d.voxelType)});
    if (!need || *need > dataSize) fail("HeaderSize -1 but " + h.dataFile.filename().string() + " is smaller than the voxels");
    d.headerOffset = dataSize - *need;
  }
  return h;
}

const VolumeReaderInfo& MetaImageReader::info() const {
  static const VolumeReaderInfo kInfo{
      "metaimage", {".mhd", ".mha"},
      "MetaImage (ITK): .mhd + raw/.zraw or .mha; 3D or 4D; uchar, short, ushort, float; Offset/TransformMatrix",
      false};
  return kInfo;
}

bool MetaImageReader::recognizes(std::span<const unsigned char> head) const {
  const std::string text(reinterpret_cast<const char*>(head.data()), head.size());
  return text.rfind("ObjectType", 0) == 0 || text.rfind("NDims", 0) == 0;
}

nlohmann::json MetaImageReader::describe(const std::filesystem::path& path, const VolumeReadOptions&) const {
  const MetaImageHeader h = readMetaImageHeader(path);
  const RawVolumeDescription& d = h.description;
  nlohmann::json j;
  j["format"] = "metaimage";
  j["compressed"] = h.compressed;
  j["data_file"] = h.dataFile.string();
  j["dimensions"] = {d.dims.x, d.dims.y, d.dims.z};
  j["timesteps"] = d.timesteps;
  j["spacing"] = {d.spacing.x, d.spacing.y, d.spacing.z};
  j["voxel_type"] = voxelTypeName(d.voxelType);
  j["stored_type"] = h.elementType;
  j["big_endian"] = d.bigEndian;
  if (d.indexToWorld) {
    j["model_to_world"] = matrixJson(indexToModelToWorld(*d.indexToWorld, d.dims));
    j["coordinates"] = "LPS";
  }
  return j;
}

VolumeSequence MetaImageReader::read(const std::filesystem::path& path, const VolumeReadOptions& options) const {
  const MetaImageHeader h = readMetaImageHeader(path);
  const RawVolumeDescription& d = h.description;
  if (!h.compressed) return readRawVolume(h.dataFile, d, options);
  io::requireRegularFile(h.dataFile);
  const auto bytes = io::checkedProduct({static_cast<std::uint64_t>(d.dims.x), static_cast<std::uint64_t>(d.dims.y),
                                         static_cast<std::uint64_t>(d.dims.z), static_cast<std::uint64_t>(d.timesteps),
                                         voxelSize(d.voxelType)});
  if (!bytes) throw std::runtime_error(path.string() + ": DimSize describes more than 2^64 bytes");
  io::checkAllocation(path, *bytes, "the voxels");
  return rawVolumeFromBytes(h.dataFile, d, io::inflateExactly(h.dataFile, d.headerOffset, *bytes), options);
}

}  // namespace voxflow
