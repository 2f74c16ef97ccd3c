#include "medical_io/nifti_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

#include "medical_io/integer_narrowing.h"
#include "voxflow/io/label_tables/label_map_table.h"
#include "voxflow/io/label_tables/label_table_file.h"
#include "voxflow/io/byte_count.h"
#include "voxflow/io/byte_order.h"
#include "voxflow/io/gzip_reader.h"
#include "voxflow/io/model_to_world.h"
#include "voxflow/io/regular_file.h"
#include "voxflow/io/size_limits.h"
#include "voxflow/io/voxel_buffer.h"

#include <nifti/nifti2_io.h>

namespace voxflow {
namespace {

// Both header versions, by byte offset (nifti1.h, nifti2.h): parsed by hand
// so that the byte order is decided before any field is trusted. NIfTI-2 has
// the same fields in wider types and another order.
constexpr std::size_t kHeader1 = 348, kHeader2 = 540;
// deflate cannot compress better than about 1032:1; a .nii.gz whose header
// claims more than that is lying, and saying so beats inflating it first.
constexpr std::uint64_t kMaxDeflateRatio = 1032;
// NIFTI_INTENT_LABEL: the values are labels (nifti1.h).
constexpr int kIntentLabel = 1002;

struct StoredType {
  short code;
  const char* name;
  std::size_t size;  // 0: not supported
};

constexpr std::array<StoredType, 17> kStoredTypes{{
    {2, "uint8", 1},      {4, "int16", 2},          {8, "int32", 4},
    {16, "float32", 4},   {64, "float64", 8},       {256, "int8", 1},
    {512, "uint16", 2},   {768, "uint32", 4},       {1024, "int64", 8},
    {1280, "uint64", 8},  {1, "binary", 0},         {32, "complex64", 0},
    {128, "rgb24", 0},    {1536, "float128", 0},    {1792, "complex128", 0},
    {2048, "complex256", 0}, {2304, "rgba32", 0},
}};

struct ParsedHeader {
  NiftiHeaderInfo info;
  int version = 1;        // NIfTI-1 or NIfTI-2
  bool pair = false;      // .hdr/.img: the voxels are in another file
  std::size_t headerSize = kHeader1;
  short datatype = 0;
  std::size_t storedSize = 0;
  std::uint64_t voxelsPerStep = 0;
  // A label map of unscaled 4- or 8-byte integers: read as stored and then
  // narrowed exactly (labelVoxels), never through float32.
  bool wideLabels = false;
  // The bytes of one voxel as readStep() hands it back.
  std::size_t outputVoxelSize() const { return wideLabels ? storedSize : voxelSize(info.voxelType); }
  std::uint64_t bytesPerStep() const { return voxelsPerStep * storedSize; }
  std::uint64_t totalBytes() const { return bytesPerStep() * static_cast<std::uint64_t>(info.timesteps); }
};

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

class HeaderFields {
 public:
  HeaderFields(const unsigned char* bytes, bool swap) : bytes_(bytes), swap_(swap) {}
  template <typename T>
  T get(std::size_t offset) const {
    unsigned char b[sizeof(T)];
    std::memcpy(b, bytes_ + offset, sizeof(T));
    if (swap_) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }

 private:
  const unsigned char* bytes_;
  bool swap_;
};

// The fields that decide what is read, whichever version held them.
struct Fields {
  std::array<std::int64_t, 8> dim{};
  short datatype = 0;
  std::array<double, 8> pixdim{};
  double voxOffset = 0;
  double slope = 0, inter = 0;
  int units = 0;
  int qformCode = 0, sformCode = 0;
  std::array<double, 6> quatern{};  // b, c, d, qoffset x, y, z
  double srow[3][4] = {};
  std::string descrip;
  int intentCode = 0;
  std::string auxFile;
};

Fields fieldsOf1(const HeaderFields& f, const unsigned char* h) {
  Fields x;
  for (int i = 0; i < 8; ++i) x.dim[i] = f.get<short>(40 + 2 * i);
  x.datatype = f.get<short>(70);
  for (int i = 0; i < 8; ++i) x.pixdim[i] = f.get<float>(76 + 4 * i);
  x.voxOffset = f.get<float>(108);
  x.slope = f.get<float>(112);
  x.inter = f.get<float>(116);
  x.units = h[123];
  x.descrip.assign(reinterpret_cast<const char*>(h + 148), strnlen(reinterpret_cast<const char*>(h + 148), 80));
  x.intentCode = f.get<short>(68);
  x.auxFile.assign(reinterpret_cast<const char*>(h + 228), strnlen(reinterpret_cast<const char*>(h + 228), 24));
  x.qformCode = f.get<short>(252);
  x.sformCode = f.get<short>(254);
  for (int i = 0; i < 6; ++i) x.quatern[i] = f.get<float>(256 + 4 * i);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) x.srow[r][c] = f.get<float>(280 + 16 * r + 4 * c);
  return x;
}

Fields fieldsOf2(const HeaderFields& f, const unsigned char* h) {
  Fields x;
  x.datatype = f.get<short>(12);
  for (int i = 0; i < 8; ++i) x.dim[i] = f.get<std::int64_t>(16 + 8 * i);
  for (int i = 0; i < 8; ++i) x.pixdim[i] = f.get<double>(104 + 8 * i);
  x.voxOffset = static_cast<double>(f.get<std::int64_t>(168));
  x.slope = f.get<double>(176);
  x.inter = f.get<double>(184);
  x.descrip.assign(reinterpret_cast<const char*>(h + 240), strnlen(reinterpret_cast<const char*>(h + 240), 80));
  x.auxFile.assign(reinterpret_cast<const char*>(h + 320), strnlen(reinterpret_cast<const char*>(h + 320), 24));
  x.qformCode = f.get<std::int32_t>(344);
  x.sformCode = f.get<std::int32_t>(348);
  for (int i = 0; i < 6; ++i) x.quatern[i] = f.get<double>(352 + 8 * i);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) x.srow[r][c] = f.get<double>(400 + 32 * r + 8 * c);
  x.units = f.get<std::int32_t>(500);
  x.intentCode = f.get<std::int32_t>(504);
  return x;
}

std::string shapeText(const NiftiHeaderInfo& h) {
  std::string s = std::to_string(h.dimensions.x) + "x" + std::to_string(h.dimensions.y) + "x" +
                  std::to_string(h.dimensions.z);
  if (h.timesteps > 1) s += "x" + std::to_string(h.timesteps);
  return s;
}

std::string claimText(const ParsedHeader& p) {
  return "header says " + shapeText(p.info) + " " + p.info.storedType + " (" +
         io::formatByteCount(p.totalBytes()) + " of voxels from byte " +
         std::to_string(p.info.dataOffset) + ")";
}

std::int32_t swapped32(std::int32_t v) {
  return static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(v)));
}

// The header's version and byte order from sizeof_hdr: 348 or 540 either way.
std::optional<std::pair<int, bool>> versionOf(const unsigned char* h) {
  std::int32_t size;
  std::memcpy(&size, h, 4);
  if (size == 348) return std::pair{1, false};
  if (swapped32(size) == 348) return std::pair{1, true};
  if (size == 540) return std::pair{2, false};
  if (swapped32(size) == 540) return std::pair{2, true};
  return std::nullopt;
}

// Every rule of nifti_reader.h, once, for both versions and both layouts.
ParsedHeader interpret(const std::filesystem::path& path, const Fields& x, ParsedHeader p) {
  NiftiHeaderInfo& info = p.info;
  if (x.dim[0] < 1 || x.dim[0] > 7)
    fail(path, "header has dim[0] = " + std::to_string(x.dim[0]) + ", must be 1..7 (corrupt header)");
  std::array<std::int64_t, 8> n{1, 1, 1, 1, 1, 1, 1, 1};
  for (int i = 1; i <= x.dim[0]; ++i) {
    if (x.dim[i] < 1 || x.dim[i] > std::numeric_limits<std::int32_t>::max())
      fail(path, "header has dim[" + std::to_string(i) + "] = " + std::to_string(x.dim[i]) +
                     (x.dim[i] < 1 ? ", must be at least 1 (corrupt header)" : ", more than 2^31 - 1"));
    n[i] = x.dim[i];
  }
  for (int i = 5; i <= 7; ++i)
    if (n[i] != 1)
      fail(path, "has " + std::to_string(x.dim[0]) + " dimensions (dim[" + std::to_string(i) + "] = " +
                     std::to_string(n[i]) + "); only 3D and 4D are supported");
  info.dimensions = {static_cast<int>(n[1]), static_cast<int>(n[2]), static_cast<int>(n[3])};
  info.timesteps = static_cast<int>(n[4]);
  p.voxelsPerStep = static_cast<std::uint64_t>(n[1]) * static_cast<std::uint64_t>(n[2]) * static_cast<std::uint64_t>(n[3]);

  p.datatype = x.datatype;
  const auto type = std::find_if(kStoredTypes.begin(), kStoredTypes.end(),
                                 [&](const StoredType& t) { return t.code == p.datatype; });
  if (type == kStoredTypes.end()) fail(path, "header has unknown datatype code " + std::to_string(p.datatype));
  if (type->size == 0)
    fail(path, std::string("has datatype ") + type->name +
                   "; supported are uint8, int8, int16, uint16, int32, uint32, int64, uint64, float32, float64");
  info.storedType = type->name;
  p.storedSize = type->size;

  // Scaling: a slope of 0 or not finite means none (the standard); a valid
  // slope with an intercept that is not a number is a broken header, not a
  // reason to drop the slope silently (nibabel refuses it too).
  info.sclSlope = x.slope;
  info.sclInter = x.inter;
  const bool slopeValid = std::isfinite(x.slope) && x.slope != 0.0;
  if (slopeValid && !std::isfinite(x.inter))
    fail(path, "has a valid scl_slope " + std::to_string(x.slope) + " but scl_inter is not a finite number");
  info.scaled = slopeValid && (x.slope != 1.0 || x.inter != 0.0);
  if (info.scaled) {
    info.voxelType = VoxelType::Float32;
  } else {
    switch (p.datatype) {
      case 2: info.voxelType = VoxelType::UInt8; break;
      case 4: info.voxelType = VoxelType::Int16; break;
      case 256: info.voxelType = VoxelType::Int16; break;  // int8 fits exactly
      case 512: info.voxelType = VoxelType::UInt16; break;
      default: info.voxelType = VoxelType::Float32; break;
    }
  }

  double spaceScale = 1.0;  // to mm
  switch (x.units & 0x07) {
    case 1: spaceScale = 1000.0; break;  // metre
    case 3: spaceScale = 0.001; break;   // micron
    default: break;                      // mm or unknown
  }
  for (int i = 0; i < 3; ++i) {
    const float s = static_cast<float>(std::fabs(x.pixdim[i + 1]) * spaceScale);
    info.spacing[i] = (std::isfinite(s) && s > 0.0f) ? s : 1.0f;
  }
  double timeScale = 0.0;  // to seconds; 0: not a time unit
  switch (x.units & 0x38) {
    case 0: timeScale = 1.0; break;  // unknown: seconds, the common case
    case 8: timeScale = 1.0; break;
    case 16: timeScale = 1e-3; break;
    case 24: timeScale = 1e-6; break;
    default: break;  // Hz, ppm, rad/s: the 4th axis is not time
  }
  double tr = static_cast<double>(static_cast<float>(x.pixdim[4])) * timeScale;
  if ((x.units & 0x38) <= 8 && tr >= 100.0) {
    // "Seconds" (or no unit) with a TR of minutes: old FSL wrote the TR in
    // milliseconds under the seconds code (nibabel's example4d.nii.gz says
    // 2000 "s"). No MR series steps that slowly, so read it as milliseconds.
    tr *= 1e-3;
    info.timeStepAssumedMilliseconds = true;
  }
  info.timeStep = (std::isfinite(tr) && tr > 0.0) ? tr : 1.0;

  // vox_offset: where the voxels start in the data file. Below the header
  // in a single file (old writers leave 0) it is taken as right after it;
  // negative or absurd, the header is broken (not zeros from nowhere).
  if (!std::isfinite(x.voxOffset) || x.voxOffset < 0.0 || x.voxOffset > 1e12)
    fail(path, "header has an impossible vox_offset " + std::to_string(x.voxOffset));
  if (p.pair) info.dataOffset = static_cast<std::uint64_t>(std::llround(x.voxOffset));
  else if (x.voxOffset < static_cast<double>(p.headerSize)) info.dataOffset = p.headerSize + 4;
  else info.dataOffset = static_cast<std::uint64_t>(std::llround(x.voxOffset));

  // Orientation: the sform when its code says so (the standard's advice),
  // else the qform; either only when it is finite and places the grid (an
  // all-zero sform does not hide a valid qform).
  const glm::dmat4 rasToLps(glm::dvec4(-1, 0, 0, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 1, 0),
                            glm::dvec4(0, 0, 0, 1));
  const auto accept = [&](const glm::dmat4& ras, const char* name) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r)
        if (!std::isfinite(ras[c][r])) return false;
    const glm::dmat4 lps = rasToLps * ras;
    if (!(std::fabs(glm::determinant(glm::dmat3(lps))) > 1e-12)) return false;  // places nothing
    info.indexToLps = lps;
    info.orientation = name;
    return true;
  };
  bool placed = false;
  if (x.sformCode > 0) {
    glm::dmat4 ras(1.0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) ras[c][r] = x.srow[r][c] * spaceScale;  // file units -> mm
    placed = accept(ras, "sform");
  }
  if (!placed && x.qformCode > 0 && std::all_of(x.quatern.begin(), x.quatern.end(), [](double v) { return std::isfinite(v); })) {
    const double qfac = x.pixdim[0] < 0.0 ? -1.0 : 1.0;
    const nifti_dmat44 m = nifti_quatern_to_dmat44(x.quatern[0], x.quatern[1], x.quatern[2], x.quatern[3], x.quatern[4],
                                                   x.quatern[5], info.spacing.x / spaceScale, info.spacing.y / spaceScale,
                                                   info.spacing.z / spaceScale, qfac);
    glm::dmat4 ras(1.0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) ras[c][r] = m.m[r][c] * spaceScale;
    accept(ras, "qform");
  }

  std::string d = x.descrip;
  while (!d.empty() && (d.back() == ' ' || d.back() == '\n')) d.pop_back();
  info.description = d;
  info.labelMap = x.intentCode == kIntentLabel;
  p.wideLabels = info.labelMap && !info.scaled &&
                 (p.datatype == 8 || p.datatype == 768 || p.datatype == 1024 || p.datatype == 1280);
  std::string aux = x.auxFile;
  while (!aux.empty() && (aux.back() == ' ' || aux.back() == '\n')) aux.pop_back();
  info.auxFile = aux;
  return p;
}

// The header (and, for a pair, which file holds the voxels) of `path`.
struct Layout {
  std::filesystem::path header, data;
  bool pair = false;
};

std::string lowerName(const std::filesystem::path& p) {
  std::string s = p.filename().string();
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

// `stem` + the first of `endings` that exists (else the first).
std::filesystem::path partner(const std::filesystem::path& file, std::size_t cut, std::initializer_list<const char*> endings) {
  const std::string name = file.filename().string();
  const std::string stem = name.substr(0, name.size() - cut);
  std::error_code ec;
  for (const char* e : endings)
    if (std::filesystem::exists(file.parent_path() / (stem + e), ec)) return file.parent_path() / (stem + e);
  return file.parent_path() / (stem + *endings.begin());
}

Layout layoutOf(const std::filesystem::path& path) {
  const std::string name = lowerName(path);
  if (endsWith(name, ".img")) return {partner(path, 4, {".hdr", ".HDR"}), path, true};
  if (endsWith(name, ".img.gz")) return {partner(path, 7, {".hdr.gz", ".hdr"}), path, true};
  if (endsWith(name, ".hdr")) return {path, partner(path, 4, {".img", ".IMG", ".img.gz"}), true};
  if (endsWith(name, ".hdr.gz")) return {path, partner(path, 7, {".img.gz", ".img"}), true};
  return {path, path, false};
}

ParsedHeader parseHeader(const std::filesystem::path& path, io::GzipReader& in, bool pair) {
  unsigned char h[kHeader2] = {};
  const std::size_t got = in.read(h, 4);
  const auto version = got == 4 ? versionOf(h) : std::nullopt;
  if (got == 4 && !version) {
    std::int32_t size;
    std::memcpy(&size, h, 4);
    fail(path, "not a NIfTI-1 file (sizeof_hdr is " + std::to_string(size) + ", must be 348; or 540 for NIfTI-2)");
  }
  const std::size_t headerSize = version && version->first == 2 ? kHeader2 : kHeader1;
  const std::size_t rest = got == 4 ? in.read(h + 4, headerSize - 4) : 0;
  if (got + rest < headerSize)
    fail(path, "holds only " + std::to_string(got + rest) + " bytes" + (in.compressed() ? " (uncompressed)" : "") +
                   ", too few for a NIfTI-" + std::to_string(headerSize == kHeader2 ? 2 : 1) + " header (" +
                   std::to_string(headerSize) + " bytes)");
  ParsedHeader p;
  p.version = version->first;
  p.headerSize = headerSize;
  p.pair = pair;
  const bool swap = version->second;
  p.info.bigEndian = (std::endian::native == std::endian::little) == swap;
  const HeaderFields f(h, swap);
  // The magic: "n+1"/"n+2" a single file, "ni1"/"ni2" a pair's header.
  const char* magic = reinterpret_cast<const char*>(h + (p.version == 1 ? 344 : 4));
  const char digit = p.version == 1 ? '1' : '2';
  const std::string single = std::string("n+") + digit, header = std::string("ni") + digit;
  if (std::memcmp(magic, single.c_str(), 3) != 0 && std::memcmp(magic, header.c_str(), 3) != 0)
    fail(path, "has no NIfTI-" + std::string(1, digit) + " magic \"" + single + "\" at byte " +
                   std::to_string(p.version == 1 ? 344 : 4) +
                   (p.version == 1 ? " (an Analyze 7.5 file?); not supported" : "; not a NIfTI-2 file"));
  if (!pair && std::memcmp(magic, header.c_str(), 3) == 0)
    fail(path, "is the header of a .hdr/.img pair (magic \"" + header + "\"); name it .hdr so that its .img is found");
  return interpret(path, p.version == 1 ? fieldsOf1(f, h) : fieldsOf2(f, h), std::move(p));
}

// A file opened and its header parsed: the voxels' reader stands at the
// header's end (a single file) or at the start of the .img (a pair).
struct Opened {
  Layout layout;
  ParsedHeader p;
  std::unique_ptr<io::GzipReader> header;
  std::unique_ptr<io::GzipReader> pairData;
  io::GzipReader& data() { return pairData ? *pairData : *header; }
};

// Opens the file(s), reads and parses the header, and does every size check
// that is possible before the voxels are read.
Opened openAndParse(const std::filesystem::path& path) {
  Opened o;
  o.layout = layoutOf(path);
  o.header = std::make_unique<io::GzipReader>(o.layout.header);
  o.p = parseHeader(o.layout.header, *o.header, o.layout.pair);
  if (o.layout.pair) o.pairData = std::make_unique<io::GzipReader>(o.layout.data);
  ParsedHeader& p = o.p;
  io::GzipReader& in = o.data();
  p.info.compressed = in.compressed();
  const auto& where = o.layout.header;
  const std::string holder = o.layout.pair ? o.layout.data.filename().string() : std::string("the file");

  const std::uint64_t fileSize = in.fileSize();
  const auto total = io::checkedProduct({p.voxelsPerStep, p.storedSize, static_cast<std::uint64_t>(p.info.timesteps)});
  const auto needed = total ? io::checkedSum(p.info.dataOffset, *total) : std::nullopt;
  if (!needed) fail(where, "header says " + shapeText(p.info) + " " + p.info.storedType + ": more than 2^64 bytes");
  if (!p.info.compressed && fileSize < *needed) {
    const std::uint64_t have = fileSize > p.info.dataOffset ? fileSize - p.info.dataOffset : 0;
    fail(where, claimText(p) + " but " + holder + " holds only " + io::formatByteCount(have) + " of voxels");
  }
  if (p.info.compressed && *needed > fileSize * kMaxDeflateRatio + 65536)
    fail(where, claimText(p) + " but a gzip file of " + io::formatByteCount(fileSize) +
                    " cannot hold that much (lying header)");
  if (p.voxelsPerStep > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()) ||
      p.totalBytes() > std::numeric_limits<std::size_t>::max() / 2)
    fail(where, claimText(p) + ": too large to load");
  return o;
}

// What readNifti() will allocate: every step in the output type.
std::uint64_t outputBytes(const ParsedHeader& p) {
  return p.voxelsPerStep * p.outputVoxelSize() * static_cast<std::uint64_t>(p.info.timesteps);
}

template <typename T>
T loadAs(const std::byte* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

// A finite stored value that becomes no finite float32 (scl_slope 1e38, a
// float64 of 1e300): refused, not turned into inf.
struct ValueOverflow {
  double stored, result;
};

template <typename Src, typename Dst>
void convertRun(const std::byte* src, std::byte* dst, std::size_t n, bool scaled, double slope, double inter) {
  for (std::size_t i = 0; i < n; ++i) {
    const double stored = static_cast<double>(loadAs<Src>(src + i * sizeof(Src)));
    const double v = scaled ? stored * slope + inter : stored;
    const Dst d = static_cast<Dst>(v);
    if constexpr (std::is_floating_point_v<Dst>)
      if (!std::isfinite(d) && std::isfinite(stored)) throw ValueOverflow{stored, v};
    std::memcpy(dst + i * sizeof(Dst), &d, sizeof d);
  }
}

// Converts `n` stored values (machine order) to the output type.
void convertInto(const ParsedHeader& p, const std::byte* src, std::byte* dst, std::size_t n) {
  const NiftiHeaderInfo& h = p.info;
  const double s = h.sclSlope, b = h.sclInter;
  if (!h.scaled && p.datatype == 256) return convertRun<std::int8_t, std::int16_t>(src, dst, n, false, 0, 0);
  switch (p.datatype) {
    case 2: return convertRun<std::uint8_t, float>(src, dst, n, h.scaled, s, b);
    case 4: return convertRun<std::int16_t, float>(src, dst, n, h.scaled, s, b);
    case 8: return convertRun<std::int32_t, float>(src, dst, n, h.scaled, s, b);
    case 16: return convertRun<float, float>(src, dst, n, h.scaled, s, b);
    case 64: return convertRun<double, float>(src, dst, n, h.scaled, s, b);
    case 256: return convertRun<std::int8_t, float>(src, dst, n, h.scaled, s, b);
    case 512: return convertRun<std::uint16_t, float>(src, dst, n, h.scaled, s, b);
    case 768: return convertRun<std::uint32_t, float>(src, dst, n, h.scaled, s, b);
    case 1024: return convertRun<std::int64_t, float>(src, dst, n, h.scaled, s, b);
    case 1280: return convertRun<std::uint64_t, float>(src, dst, n, h.scaled, s, b);
    default: throw std::logic_error("convertInto: datatype without conversion");
  }
}

bool keptAsStored(const ParsedHeader& p) {
  return p.wideLabels ||
         (!p.info.scaled && (p.datatype == 2 || p.datatype == 4 || p.datatype == 512 || p.datatype == 16));
}

// Reads one step into its output type, chunk by chunk. A plain file's size
// was checked against the header, so its buffer is allocated at once; a
// .nii.gz's grows as its data arrives, so a lying header cannot make us
// allocate what the stream does not hold, unless the step is at most
// `believable` bytes: then it is allocated at once (growing by doubling
// peaked near 2x the decoded data). Returns fewer bytes than a step needs
// when the data ends early.
std::vector<std::byte> readStep(io::GzipReader& in, const ParsedHeader& p, std::uint64_t believable) {
  const bool swap = io::needsSwap(p.info.bigEndian);
  const std::size_t outSize = p.outputVoxelSize();
  const std::size_t total = p.voxelsPerStep;
  std::vector<std::byte> out;
  if (!p.info.compressed || total * outSize <= believable) io::resizeVoxelBuffer(out, total * outSize);
  std::vector<std::byte> chunk;
  constexpr std::size_t kChunkVoxels = std::size_t{1} << 20;
  std::size_t done = 0;
  while (done < total) {
    std::size_t m = std::min(kChunkVoxels, total - done);
    if (out.size() < (done + m) * outSize) {
      io::resizeVoxelBuffer(out, std::min(total * outSize, std::max(2 * out.size(), (done + m) * outSize)));
      m = std::min(m, out.size() / outSize - done);
    }
    std::byte* dst = out.data() + done * outSize;
    std::byte* src = dst;
    if (!keptAsStored(p)) {
      chunk.resize(m * p.storedSize);
      src = chunk.data();
    }
    const std::size_t want = m * p.storedSize;
    const std::size_t got = in.read(src, want);
    const std::size_t whole = got / p.storedSize;
    std::span<std::byte> read(src, whole * p.storedSize);
    if (swap) io::swapBytesInPlace(read, p.storedSize);
    if (!keptAsStored(p)) convertInto(p, src, dst, whole);
    done += whole;
    if (got < want) {
      out.resize(done * outSize);
      return out;
    }
  }
  out.resize(done * outSize);
  return out;
}

// The colour table a label map's aux_file names, when it is a plain file
// name of a file beside the header: aux_file often holds other things (FSL
// writes a colour map's name there), so a name that is no file there is
// not an error; a file that is there but no table is one (readLabelTableFile).
std::optional<std::filesystem::path> colourTableBeside(const std::filesystem::path& header, const std::string& aux) {
  if (aux.empty() || aux.find('/') != std::string::npos || aux.find('\\') != std::string::npos || aux == "." ||
      aux == "..")
    return std::nullopt;
  const std::filesystem::path candidate = header.parent_path() / aux;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(candidate, ec)) return std::nullopt;
  return candidate;
}

// A whole number as text, however large (a uint64 label beyond 2^63).
std::string wholeText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", v);
  return text;
}

// Unscaled 4- and 8-byte integer labels, read as stored: narrowed to
// uint16, int16 or uint32 when every value fits one, else refused.
template <typename T>
VoxelType narrowStoredLabels(const std::filesystem::path& where, const NiftiHeaderInfo& h,
                             std::vector<std::vector<std::byte>>& steps) {
  StoredValueRange range;
  for (const auto& s : steps) scanStoredValues<T>(s, range);
  const auto to = narrowTypeFor(range);
  if (!to)
    fail(where, "is a label map (intent_code 1002) but its " + h.storedType + " values run from " +
                    wholeText(range.lo) + " to " + wholeText(range.hi) +
                    "; labels must be whole numbers from 0 to 4294967295 (or -32768 to 32767)");
  for (auto& s : steps) narrowInPlace<T>(s, *to);
  return *to;
}

// A label map's voxels as integers: uint8, int16 and uint16 as they are;
// unscaled int32, uint32, int64 and uint64 as stored, narrowed exactly
// (narrowStoredLabels); what was read as float32 (float, scaled) narrowed
// to uint16, int16 or uint32 when every value of every step is a whole
// number that fits (integer_narrowing.h), else refused: a label's value is
// its name. Through float32, every whole number below 2^24 is exact and no
// other rounds onto one (2^24 + 1 rounds to 2^24), so there 2^24 and above
// are refused rather than possibly a label rounded into another.
VoxelType labelVoxels(const std::filesystem::path& where, const ParsedHeader& p,
                      std::vector<std::vector<std::byte>>& steps) {
  const NiftiHeaderInfo& h = p.info;
  if (p.wideLabels) {
    switch (p.datatype) {
      case 8: return narrowStoredLabels<std::int32_t>(where, h, steps);
      case 768: return narrowStoredLabels<std::uint32_t>(where, h, steps);
      case 1024: return narrowStoredLabels<std::int64_t>(where, h, steps);
      default: return narrowStoredLabels<std::uint64_t>(where, h, steps);
    }
  }
  if (h.voxelType != VoxelType::Float32) return h.voxelType;
  constexpr double kExactInFloat = 16777215.0;  // 2^24 - 1
  StoredValueRange range;
  for (const auto& s : steps) scanStoredValues<float>(s, range);
  const auto to = narrowTypeFor(range);
  if (!to || range.hi > kExactInFloat)
    fail(where, "is a label map (intent_code 1002) but its " + h.storedType + " values" +
                    (h.scaled ? std::string(" scaled by scl_slope/scl_inter") : std::string()) +
                    (!range.whole ? std::string(" are not all whole numbers")
                                  : " run from " + wholeText(range.lo) + " to " + wholeText(range.hi) +
                                        (to ? ", beyond 16777215 (2^24 - 1), above which float values cannot tell "
                                              "neighbouring labels apart"
                                            : ", below -32768 and beyond 16 bits")) +
                    "; such labels must be whole numbers from 0 to 16777215 (or -32768 to 32767); integer labels "
                    "stored unscaled may go to 4294967295");
  for (auto& s : steps) narrowInPlace<float>(s, *to);
  return *to;
}

}  // namespace

NiftiHeaderInfo readNiftiHeader(const std::filesystem::path& path) { return openAndParse(path).p.info; }

VolumeSequence readNifti(const std::filesystem::path& path, const VolumeReadOptions& options) {
  Opened o = openAndParse(path);
  const ParsedHeader& p = o.p;
  const NiftiHeaderInfo& h = p.info;
  const auto& where = o.layout.header;
  io::GzipReader& in = o.data();

  // A single file: extensions between the header and the voxels, skipped.
  const std::uint64_t gap = o.layout.pair ? h.dataOffset : h.dataOffset - p.headerSize;
  if (in.skip(gap) < gap)
    fail(where, "vox_offset " + std::to_string(h.dataOffset) + " lies beyond the end of the data (" +
                    io::formatByteCount(in.position()) + ")");

  io::checkAllocation(where, outputBytes(p), claimText(p).substr(std::string("header says ").size()) + " as " +
                                                 (p.wideLabels ? h.storedType : std::string(voxelTypeName(h.voxelType))));
  std::vector<std::vector<std::byte>> buffers;
  std::vector<double> times;
  const std::uint64_t stepBytes = p.voxelsPerStep * p.outputVoxelSize();
  // A step of compressed data up to 16x the file's size is believed (medical
  // volumes deflate 2x to 10x); a larger claim must be proved by the stream.
  const std::uint64_t believable = 16 * in.fileSize();
  for (int t = 0; t < h.timesteps; ++t) {
    std::vector<std::byte> voxels;
    try {
      voxels = readStep(in, p, believable);
    } catch (const ValueOverflow& e) {
      fail(where, "the stored value " + std::to_string(e.stored) + (h.scaled ? " scaled by scl_slope " +
                                                                        std::to_string(h.sclSlope) + " and scl_inter " +
                                                                        std::to_string(h.sclInter) : std::string()) +
                      " is " + std::to_string(e.result) + ", beyond what float32 holds");
    }
    if (voxels.size() < stepBytes) {
      const std::uint64_t have = in.position() - h.dataOffset;
      fail(where, claimText(p) + " but the file holds only " + io::formatByteCount(have) + " of voxels" +
                      (in.truncated() ? " (the gzip stream is cut off)" : ""));
    }
    buffers.push_back(std::move(voxels));
    times.push_back(t * h.timeStep);
    options.report(static_cast<float>(t + 1) / static_cast<float>(h.timesteps), "reading " + path.filename().string());
  }
  const VoxelType type = h.labelMap ? labelVoxels(where, p, buffers) : h.voxelType;
  std::vector<std::shared_ptr<Volume>> steps;
  for (auto& voxels : buffers) {
    auto volume = std::make_shared<Volume>(h.dimensions, type, std::move(voxels), h.spacing);
    if (h.orientation != "none") volume->setModelToWorld(glm::mat4(indexToModelToWorld(h.indexToLps, h.dimensions)));
    steps.push_back(std::move(volume));
  }
  if (h.labelMap) {
    // Names and colours from the aux_file's table where there is one; the
    // values present without a name get "Label N".
    const auto tableFile = colourTableBeside(where, h.auxFile);
    const LabelTable named = tableFile ? readLabelTableFile(*tableFile) : LabelTable();
    std::vector<std::uint32_t> present;
    for (const auto& v : steps) {
      const auto values = v->distinctValues();
      present.insert(present.end(), values.begin(), values.end());
    }
    const auto table = std::make_shared<const LabelTable>(labelMapTable(present, named, type));
    for (const auto& v : steps) v->setLabels(table);
  }
  applyReadOptions(path, steps, options);
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

const VolumeReaderInfo& NiftiReader::info() const {
  static const VolumeReaderInfo kInfo{
      "nifti", {".nii", ".nii.gz", ".hdr", ".img", ".hdr.gz", ".img.gz"},
      "NIfTI-1 and NIfTI-2 (.nii, .nii.gz, .hdr/.img pairs), 3D or 4D (a time series), every common datatype, "
      "scl_slope/inter, sform/qform; label maps (intent_code 1002) named by the colour table in aux_file",
      false};
  return kInfo;
}

bool NiftiReader::recognizes(std::span<const unsigned char> head) const {
  // An uncompressed single file: sizeof_hdr 348 in either byte order and
  // "n+1" at 344, or 540 and "n+2" at 4.
  if (head.size() < kHeader1) return false;
  const auto version = versionOf(head.data());
  if (!version) return false;
  return version->first == 1 ? std::memcmp(head.data() + 344, "n+1", 4) == 0
                             : std::memcmp(head.data() + 4, "n+2", 3) == 0;
}

nlohmann::json NiftiReader::describe(const std::filesystem::path& path, const VolumeReadOptions&) const {
  const Opened o = openAndParse(path);
  const NiftiHeaderInfo& h = o.p.info;
  nlohmann::json j;
  j["format"] = "nifti-" + std::to_string(o.p.version) + (o.layout.pair ? "-pair" : "");
  j["compressed"] = h.compressed;
  j["dimensions"] = {h.dimensions.x, h.dimensions.y, h.dimensions.z};
  j["timesteps"] = h.timesteps;
  j["spacing"] = {h.spacing.x, h.spacing.y, h.spacing.z};
  j["voxel_type"] = voxelTypeName(h.voxelType);
  j["stored_type"] = h.storedType;
  if (h.scaled) j["scaling"] = {{"slope", h.sclSlope}, {"inter", h.sclInter}};
  if (!h.description.empty()) j["description"] = h.description;
  if (!h.auxFile.empty()) j["aux_file"] = h.auxFile;
  if (h.labelMap) {
    j["intent"] = "label";
    if (const auto table = colourTableBeside(o.layout.header, h.auxFile)) {
      j["label_table"] = table->string();
      j["label_table_format"] = labelTableFormatName(
          labelTableFormatOf(*table, readRegularFile(*table, "label table", std::size_t{16} << 20)));
    }
    // Wide stored types become 16-bit labels only when the values fit: that
    // takes the voxels.
    if (o.p.wideLabels || h.voxelType == VoxelType::Float32) j["voxel_type"] = voxelTypeName(readNifti(path).step(0)->voxelType());
  }
  j["orientation"] = h.orientation;
  if (h.orientation != "none") {
    j["model_to_world"] = matrixJson(indexToModelToWorld(h.indexToLps, h.dimensions));
    j["coordinates"] = "LPS";
  }
  nlohmann::json times = nlohmann::json::array();
  for (int t = 0; t < h.timesteps; ++t) times.push_back(t * h.timeStep);
  j["times"] = times;
  return j;
}

VolumeSequence NiftiReader::read(const std::filesystem::path& path, const VolumeReadOptions& options) const {
  return readNifti(path, options);
}

}  // namespace voxflow
