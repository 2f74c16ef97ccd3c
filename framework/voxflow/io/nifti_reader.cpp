#include "voxflow/io/nifti_reader.h"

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

namespace voxflow {
namespace {

// NIfTI-1 header layout (nifti1.h), by byte offset: parsed by hand so that
// the byte order can be decided before any field is trusted.
constexpr std::size_t kHeaderSize = 348;
constexpr std::size_t kOffDim = 40, kOffDatatype = 70, kOffPixdim = 76, kOffVoxOffset = 108,
                      kOffSclSlope = 112, kOffSclInter = 116, kOffXyztUnits = 123,
                      kOffDescrip = 148, kOffMagic = 344;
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

// Reads up to `n` bytes, growing the buffer as data arrives, so that a lying
// .nii.gz header cannot make us allocate gigabytes before the data runs out.
std::vector<std::byte> readUpTo(io::GzipReader& in, std::size_t n) {
  std::vector<std::byte> buf;
  std::size_t got = 0;
  while (got < n) {
    const std::size_t target = std::min(n, std::max<std::size_t>(2 * got, std::size_t{64} << 20));
    buf.resize(target);
    const std::size_t r = in.read(buf.data() + got, target - got);
    got += r;
    if (got < target) break;
  }
  buf.resize(got);
  return buf;
}

template <typename T>
T loadAs(const std::byte* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <typename Src>
void toFloat(const std::vector<std::byte>& src, std::vector<std::byte>& out, bool scaled, double slope,
             double inter) {
  const std::size_t n = src.size() / sizeof(Src);
  out.resize(n * sizeof(float));
  for (std::size_t i = 0; i < n; ++i) {
    double v = static_cast<double>(loadAs<Src>(src.data() + i * sizeof(Src)));
    if (scaled) v = v * slope + inter;
    const float f = static_cast<float>(v);
    std::memcpy(out.data() + i * sizeof(float), &f, sizeof f);
  }
}

// Converts one step's stored bytes (already in machine order) to the output type.
std::vector<std::byte> convert(const ParsedHeader& p, std::vector<std::byte> src) {
  const NiftiHeaderInfo& h = p.info;
  const bool native = !h.scaled && (p.datatype == 2 || p.datatype == 4 || p.datatype == 512 || p.datatype == 16);
  if (native) return src;
  std::vector<std::byte> out;
  if (!h.scaled && p.datatype == 256) {  // int8 -> int16
    out.resize(src.size() * 2);
    for (std::size_t i = 0; i < src.size(); ++i) {
      const std::int16_t v = static_cast<std::int8_t>(src[i]);
      std::memcpy(out.data() + 2 * i, &v, 2);
    }
    return out;
  }
  const double s = h.sclSlope, b = h.sclInter;
  switch (p.datatype) {
    case 2: toFloat<std::uint8_t>(src, out, h.scaled, s, b); break;
    case 4: toFloat<std::int16_t>(src, out, h.scaled, s, b); break;
    case 8: toFloat<std::int32_t>(src, out, h.scaled, s, b); break;
    case 16: toFloat<float>(src, out, h.scaled, s, b); break;
    case 64: toFloat<double>(src, out, h.scaled, s, b); break;
    case 256: toFloat<std::int8_t>(src, out, h.scaled, s, b); break;
    case 512: toFloat<std::uint16_t>(src, out, h.scaled, s, b); break;
    case 768: toFloat<std::uint32_t>(src, out, h.scaled, s, b); break;
    case 1024: toFloat<std::int64_t>(src, out, h.scaled, s, b); break;
    case 1280: toFloat<std::uint64_t>(src, out, h.scaled, s, b); break;
    default: throw std::logic_error("convert: datatype without conversion");
  }
  return out;
}

}  // namespace

NiftiHeaderInfo readNiftiHeader(const std::filesystem::path& path) {
  io::GzipReader in(path);
  return openAndParse(path, in).info;
}

VolumeSequence readNifti(const std::filesystem::path& path) {
  io::GzipReader in(path);
  const ParsedHeader p = openAndParse(path, in);
  const NiftiHeaderInfo& h = p.info;

  const std::uint64_t gap = h.dataOffset - kHeaderSize;  // extensions, skipped
  if (in.skip(gap) < gap) {
    fail(path, "vox_offset " + std::to_string(h.dataOffset) + " lies beyond the end of the data (" +
                   io::formatByteCount(in.position()) + ")");
  }

  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  const bool swap = io::needsSwap(h.bigEndian);
  for (int t = 0; t < h.timesteps; ++t) {
    std::vector<std::byte> raw = readUpTo(in, p.bytesPerStep());
    if (raw.size() < p.bytesPerStep()) {
      const std::uint64_t have = in.position() - h.dataOffset;
      fail(path, claimText(p) + " but the file holds only " + io::formatByteCount(have) + " of voxels" +
                     (in.truncated() ? " (the gzip stream is cut off)" : ""));
    }
    if (swap) io::swapBytesInPlace(raw, p.storedSize);
    steps.push_back(std::make_shared<Volume>(h.dimensions, h.voxelType, convert(p, std::move(raw)),
                                                   h.spacing));
    times.push_back(t * h.timeStep);
  }
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

}  // namespace voxflow
