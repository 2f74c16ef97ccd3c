#include "medical_io/nifti_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "voxflow/io/byte_count.h"
#include "voxflow/io/byte_order.h"
#include "voxflow/io/gzip_reader.h"
#include "voxflow/io/input_file.h"
#include "voxflow/io/model_to_world.h"
#include "medical_io/nifticlib_reader.h"
#include "voxflow/io/size_limits.h"
#include "voxflow/io/voxel_buffer.h"

#include <nifti/nifti2_io.h>

namespace voxflow {
namespace {

// NIfTI-1 header layout (nifti1.h), by byte offset: parsed by hand so that
// the byte order can be decided before any field is trusted.
constexpr std::size_t kHeaderSize = 348;
constexpr std::size_t kOffDim = 40, kOffDatatype = 70, kOffPixdim = 76, kOffVoxOffset = 108,
                      kOffSclSlope = 112, kOffSclInter = 116, kOffXyztUnits = 123,
                      kOffDescrip = 148, kOffQformCode = 252, kOffSformCode = 254, kOffQuatern = 256,
                      kOffSrow = 280, kOffMagic = 344;
// deflate cannot compress better than about 1032:1; a .nii.gz whose header
// claims more than that is lying, and saying so beats inflating it first.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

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
  short datatype = 0;
  std::size_t storedSize = 0;
  std::uint64_t voxelsPerStep = 0;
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

ParsedHeader parseHeader(const std::filesystem::path& path, const unsigned char* h) {
  std::int32_t sizeofHdr;
  std::memcpy(&sizeofHdr, h, 4);
  const auto swapped32 = [](std::int32_t v) {
    auto u = static_cast<std::uint32_t>(v);
    return static_cast<std::int32_t>((u >> 24) | ((u >> 8) & 0xff00u) | ((u << 8) & 0xff0000u) | (u << 24));
  };
  bool swap = false;
  if (sizeofHdr == 348) {
    swap = false;
  } else if (swapped32(sizeofHdr) == 348) {
    swap = true;
  } else if (sizeofHdr == 540 || swapped32(sizeofHdr) == 540) {
    fail(path, "is a NIfTI-2 file; only NIfTI-1 is supported");
  } else {
    fail(path, "not a NIfTI-1 file (sizeof_hdr is " + std::to_string(sizeofHdr) + ", must be 348)");
  }
  const char* magic = reinterpret_cast<const char*>(h + kOffMagic);
  if (std::memcmp(magic, "ni1", 4) == 0) {
    fail(path, "is the header of a NIfTI-1 .hdr/.img pair; only single .nii/.nii.gz files are supported");
  }
  if (std::memcmp(magic, "n+1", 3) != 0) {
    fail(path, "has no NIfTI-1 magic \"n+1\" at byte 344 (an Analyze 7.5 file?); not supported");
  }

  const HeaderFields f(h, swap);
  ParsedHeader p;
  NiftiHeaderInfo& info = p.info;
  info.bigEndian = (std::endian::native == std::endian::little) == swap;

  std::array<short, 8> dim{};
  for (int i = 0; i < 8; ++i) dim[i] = f.get<short>(kOffDim + 2 * i);
  if (dim[0] < 1 || dim[0] > 7) {
    fail(path, "header has dim[0] = " + std::to_string(dim[0]) + ", must be 1..7 (corrupt header)");
  }
  std::array<int, 8> n{1, 1, 1, 1, 1, 1, 1, 1};
  for (int i = 1; i <= dim[0]; ++i) {
    if (dim[i] < 1) {
      fail(path, "header has dim[" + std::to_string(i) + "] = " + std::to_string(dim[i]) +
                     ", must be at least 1 (corrupt header)");
    }
    n[i] = dim[i];
  }
  for (int i = 5; i <= 7; ++i) {
    if (n[i] != 1) {
      fail(path, "has " + std::to_string(dim[0]) + " dimensions (dim[" + std::to_string(i) +
                     "] = " + std::to_string(n[i]) + "); only 3D and 4D are supported");
    }
  }
  info.dimensions = {n[1], n[2], n[3]};
  info.timesteps = n[4];
  p.voxelsPerStep = static_cast<std::uint64_t>(n[1]) * n[2] * n[3];

  p.datatype = f.get<short>(kOffDatatype);
  const auto type = std::find_if(kStoredTypes.begin(), kStoredTypes.end(),
                                 [&](const StoredType& t) { return t.code == p.datatype; });
  if (type == kStoredTypes.end()) {
    fail(path, "header has unknown datatype code " + std::to_string(p.datatype));
  }
  if (type->size == 0) {
    fail(path, std::string("has datatype ") + type->name +
                   "; supported are uint8, int8, int16, uint16, int32, uint32, int64, uint64, float32, float64");
  }
  info.storedType = type->name;
  p.storedSize = type->size;

  const float slope = f.get<float>(kOffSclSlope);
  const float inter = f.get<float>(kOffSclInter);
  info.sclSlope = slope;
  info.sclInter = inter;
  info.scaled = std::isfinite(slope) && std::isfinite(inter) && slope != 0.0f &&
                (slope != 1.0f || inter != 0.0f);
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

  const unsigned char units = h[kOffXyztUnits];
  float spaceScale = 1.0f;  // to mm
  switch (units & 0x07) {
    case 1: spaceScale = 1000.0f; break;  // metre
    case 3: spaceScale = 0.001f; break;   // micron
    default: break;                       // mm or unknown
  }
  for (int i = 0; i < 3; ++i) {
    const float s = std::fabs(f.get<float>(kOffPixdim + 4 * (i + 1))) * spaceScale;
    info.spacing[i] = (std::isfinite(s) && s > 0.0f) ? s : 1.0f;
  }
  double timeScale = 0.0;  // to seconds; 0: not a time unit
  switch (units & 0x38) {
    case 0: timeScale = 1.0; break;  // unknown: seconds, the common case
    case 8: timeScale = 1.0; break;
    case 16: timeScale = 1e-3; break;
    case 24: timeScale = 1e-6; break;
    default: break;  // Hz, ppm, rad/s: the 4th axis is not time
  }
  double tr = static_cast<double>(f.get<float>(kOffPixdim + 16)) * timeScale;
  if ((units & 0x38) <= 8 && tr >= 100.0) {
    // "Seconds" (or no unit) with a TR of minutes: old FSL wrote the TR in
    // milliseconds under the seconds code (nibabel's example4d.nii.gz says
    // 2000 "s"). No MR series steps that slowly, so read it as milliseconds.
    tr *= 1e-3;
    info.timeStepAssumedMilliseconds = true;
  }
  info.timeStep = (std::isfinite(tr) && tr > 0.0) ? tr : 1.0;

  const float voxOffset = f.get<float>(kOffVoxOffset);
  if (!std::isfinite(voxOffset) || voxOffset > 1e12f) {
    fail(path, "header has an impossible vox_offset " + std::to_string(voxOffset));
  }
  info.dataOffset = voxOffset < static_cast<float>(kHeaderSize)
                        ? 352
                        : static_cast<std::uint64_t>(std::llround(voxOffset));

  // Orientation: sform preferred (the standard's advice), then qform.
  const short qformCode = f.get<short>(kOffQformCode);
  const short sformCode = f.get<short>(kOffSformCode);
  glm::dmat4 ras(1.0);
  bool finite = true;
  if (sformCode > 0) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) {
        const double v = f.get<float>(kOffSrow + 16 * r + 4 * c);
        finite = finite && std::isfinite(v);
        ras[c][r] = v * spaceScale;  // file units -> mm
      }
    if (finite) info.orientation = "sform";
  }
  if (info.orientation == "none" && qformCode > 0) {
    double q[6];
    for (int i = 0; i < 6; ++i) q[i] = f.get<float>(kOffQuatern + 4 * i);
    const double qfac = f.get<float>(kOffPixdim) < 0.0f ? -1.0 : 1.0;
    finite = std::all_of(q, q + 6, [](double v) { return std::isfinite(v); });
    if (finite) {
      const nifti_dmat44 m = nifti_quatern_to_dmat44(q[0], q[1], q[2], q[3], q[4], q[5], info.spacing.x / spaceScale,
                                                     info.spacing.y / spaceScale, info.spacing.z / spaceScale, qfac);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) ras[c][r] = m.m[r][c] * spaceScale;
      info.orientation = "qform";
    }
  }
  if (info.orientation != "none") {
    // NIfTI's world is RAS (+x right, +y anterior); Voxflow's is DICOM's LPS.
    const glm::dmat4 rasToLps(glm::dvec4(-1, 0, 0, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 1, 0),
                              glm::dvec4(0, 0, 0, 1));
    info.indexToLps = rasToLps * ras;
    if (std::fabs(glm::determinant(glm::dmat3(info.indexToLps))) < 1e-12) {
      info.orientation = "none";  // a degenerate matrix places nothing
      info.indexToLps = glm::dmat4(1.0);
    }
  }

  const char* descrip = reinterpret_cast<const char*>(h + kOffDescrip);
  std::string d(descrip, strnlen(descrip, 80));
  while (!d.empty() && (d.back() == ' ' || d.back() == '\n')) d.pop_back();
  info.description = d;
  return p;
}

// Opens the file, reads and parses the header, and does every size check
// that is possible before the voxels are read.
ParsedHeader openAndParse(const std::filesystem::path& path, io::GzipReader& in) {
  unsigned char header[kHeaderSize];
  const std::size_t got = in.read(header, kHeaderSize);
  if (got < kHeaderSize) {
    fail(path, "holds only " + std::to_string(got) + " bytes" + (in.compressed() ? " (uncompressed)" : "") +
                   ", too few for a NIfTI-1 header (348 bytes)");
  }
  ParsedHeader p = parseHeader(path, header);
  p.info.compressed = in.compressed();

  std::error_code ec;
  const std::uint64_t fileSize = std::filesystem::file_size(path, ec);
  if (ec) fail(path, "cannot get its size: " + ec.message());
  const std::uint64_t needed = p.info.dataOffset + p.totalBytes();
  if (!p.info.compressed && fileSize < needed) {
    const std::uint64_t have = fileSize > p.info.dataOffset ? fileSize - p.info.dataOffset : 0;
    fail(path, claimText(p) + " but the file holds only " + io::formatByteCount(have) + " of voxels");
  }
  if (p.info.compressed && needed > fileSize * kMaxDeflateRatio + 65536) {
    fail(path, claimText(p) + " but a gzip file of " + io::formatByteCount(fileSize) +
                   " cannot hold that much (lying header)");
  }
  if (p.voxelsPerStep > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()) ||
      p.totalBytes() > std::numeric_limits<std::size_t>::max() / 2) {
    fail(path, claimText(p) + ": too large to load");
  }
  return p;
}

// What readNifti() will allocate: every step in the output type.
std::uint64_t outputBytes(const ParsedHeader& p) {
  return p.voxelsPerStep * voxelSize(p.info.voxelType) * static_cast<std::uint64_t>(p.info.timesteps);
}

template <typename T>
T loadAs(const std::byte* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <typename Src, typename Dst>
void convertRun(const std::byte* src, std::byte* dst, std::size_t n, bool scaled, double slope, double inter) {
  for (std::size_t i = 0; i < n; ++i) {
    double v = static_cast<double>(loadAs<Src>(src + i * sizeof(Src)));
    if (scaled) v = v * slope + inter;
    const Dst d = static_cast<Dst>(v);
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
  return !p.info.scaled && (p.datatype == 2 || p.datatype == 4 || p.datatype == 512 || p.datatype == 16);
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
  const std::size_t outSize = voxelSize(p.info.voxelType);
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

}  // namespace

NiftiHeaderInfo readNiftiHeader(const std::filesystem::path& path) {
  io::requireRegularFile(path);
  io::GzipReader in(path);
  return openAndParse(path, in).info;
}

VolumeSequence readNifti(const std::filesystem::path& path, const VolumeReadOptions& options) {
  io::requireRegularFile(path);
  io::GzipReader in(path);
  const ParsedHeader p = openAndParse(path, in);
  const NiftiHeaderInfo& h = p.info;

  const std::uint64_t gap = h.dataOffset - kHeaderSize;  // extensions, skipped
  if (in.skip(gap) < gap) {
    fail(path, "vox_offset " + std::to_string(h.dataOffset) + " lies beyond the end of the data (" +
                   io::formatByteCount(in.position()) + ")");
  }

  io::checkAllocation(path, outputBytes(p), claimText(p).substr(std::string("header says ").size()) + " as " +
                                                std::string(voxelTypeName(h.voxelType)));
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  const std::uint64_t stepBytes = p.voxelsPerStep * voxelSize(h.voxelType);
  // A step of compressed data up to 16x the file's size is believed (medical
  // volumes deflate 2x to 10x); a larger claim must be proved by the stream.
  const std::uint64_t believable = 16 * std::filesystem::file_size(path);
  for (int t = 0; t < h.timesteps; ++t) {
    std::vector<std::byte> voxels = readStep(in, p, believable);
    if (voxels.size() < stepBytes) {
      const std::uint64_t have = in.position() - h.dataOffset;
      fail(path, claimText(p) + " but the file holds only " + io::formatByteCount(have) + " of voxels" +
                     (in.truncated() ? " (the gzip stream is cut off)" : ""));
    }
    auto volume = std::make_shared<Volume>(h.dimensions, h.voxelType, std::move(voxels), h.spacing);
    if (h.orientation != "none") volume->setModelToWorld(glm::mat4(indexToModelToWorld(h.indexToLps, h.dimensions)));
    steps.push_back(std::move(volume));
    times.push_back(t * h.timeStep);
    options.report(static_cast<float>(t + 1) / static_cast<float>(h.timesteps), "reading " + path.filename().string());
  }
  applyPlacement(steps, options);
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

}  // namespace voxflow

namespace voxflow {

namespace {

// "nifti-2" or "nifti-1-pair", for files nifticlib reads.
std::string nifti2OrPair(const std::filesystem::path& path) {
  io::GzipReader in(path);
  unsigned char head[4] = {};
  in.read(head, 4);
  std::int32_t size;
  std::memcpy(&size, head, 4);
  return size == 540 || static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(size))) == 540
             ? "nifti-2"
             : "nifti-1-pair";
}

}  // namespace

const VolumeReaderInfo& NiftiReader::info() const {
  static const VolumeReaderInfo kInfo{
      "nifti", {".nii", ".nii.gz", ".hdr", ".img", ".hdr.gz", ".img.gz"},
      "NIfTI-1 and NIfTI-2 (.nii, .nii.gz, .hdr/.img pairs), 3D or 4D (a time series), every common datatype, "
      "scl_slope/inter, sform/qform",
      false};
  return kInfo;
}

bool NiftiReader::recognizes(std::span<const unsigned char> head) const {
  // An uncompressed single file: sizeof_hdr 348 in either byte order and "n+1".
  if (head.size() < kHeaderSize) return false;
  const bool size = (head[0] == 0x5c && head[1] == 1 && head[2] == 0 && head[3] == 0) ||
                    (head[0] == 0 && head[1] == 0 && head[2] == 1 && head[3] == 0x5c);
  const bool size2 = (head[0] == 0x1c && head[1] == 2 && head[2] == 0 && head[3] == 0) ||
                     (head[0] == 0 && head[1] == 0 && head[2] == 2 && head[3] == 0x1c);
  return (size && std::memcmp(head.data() + kOffMagic, "n+1", 4) == 0) ||
         (size2 && std::memcmp(head.data() + 4, "n+2", 3) == 0);
}

nlohmann::json NiftiReader::describe(const std::filesystem::path& path, const VolumeReadOptions&) const {
  io::requireRegularFile(path);
  const bool viaLib = needsNifticlib(path);
  const NiftiHeaderInfo h = viaLib ? readNiftiHeaderWithNifticlib(path) : readNiftiHeader(path);
  nlohmann::json j;
  j["format"] = viaLib ? nifti2OrPair(path) : "nifti-1";
  j["compressed"] = h.compressed;
  j["dimensions"] = {h.dimensions.x, h.dimensions.y, h.dimensions.z};
  j["timesteps"] = h.timesteps;
  j["spacing"] = {h.spacing.x, h.spacing.y, h.spacing.z};
  j["voxel_type"] = voxelTypeName(h.voxelType);
  j["stored_type"] = h.storedType;
  if (h.scaled) j["scaling"] = {{"slope", h.sclSlope}, {"inter", h.sclInter}};
  if (!h.description.empty()) j["description"] = h.description;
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
  io::requireRegularFile(path);
  if (needsNifticlib(path)) return readNiftiWithNifticlib(path, options);
  return readNifti(path, options);
}

}  // namespace voxflow
