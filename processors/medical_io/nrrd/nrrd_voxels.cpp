#include "medical_io/nrrd/nrrd_voxels.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <istream>
#include <stdexcept>

#include "medical_io/integer_narrowing.h"
#include "voxflow/io/byte_count.h"
#include "voxflow/io/byte_order.h"
#include "voxflow/io/gzip_reader.h"
#include "voxflow/io/part_read.h"
#include "voxflow/io/regular_file.h"
#include "voxflow/io/size_limits.h"
#include "voxflow/io/voxel_buffer.h"

namespace voxflow {
namespace {

// As in the NIfTI reader: deflate cannot compress better than about 1032:1.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

// The offset just after `lines` lines from `offset` (line skip: text lines
// before the data). Throws when the file ends first.
std::uint64_t afterLines(const std::filesystem::path& headerPath, const NrrdHeader& h) {
  InputFile file(h.dataFile, "NRRD data file");
  std::istream& in = file.stream();
  in.seekg(static_cast<std::streamoff>(h.dataOffset));
  std::streambuf* buffer = in.rdbuf();
  std::uint64_t position = h.dataOffset;
  for (std::int64_t line = 0; line < h.lineSkip; ++line) {
    while (true) {
      const int c = buffer->sbumpc();
      if (c == std::char_traits<char>::eof())
        fail(headerPath, "'line skip: " + std::to_string(h.lineSkip) + "' but " + h.dataFile.filename().string() +
                             " has only " + std::to_string(line) + " lines");
      ++position;
      if (c == '\n') break;
    }
  }
  return position;
}

std::string claim(const NrrdHeader& h, std::uint64_t total, std::uint64_t from) {
  return "header says " + nrrdShapeText(h) + " (" + io::formatByteCount(total) + " of voxels from byte " +
         std::to_string(from) + (h.detached ? " of " + h.dataFile.filename().string() : std::string()) + ")";
}

template <typename Src>
void doubleToFloat(const std::filesystem::path& path, std::vector<std::byte>& bytes) {
  const std::size_t n = bytes.size() / sizeof(Src);
  for (std::size_t i = 0; i < n; ++i) {
    Src v;
    std::memcpy(&v, bytes.data() + i * sizeof(Src), sizeof(Src));
    const float f = static_cast<float>(v);
    if (!std::isfinite(f) && std::isfinite(v))
      fail(path, "the stored double " + std::to_string(v) + " is beyond what float32 holds");
    std::memcpy(bytes.data() + i * sizeof(float), &f, sizeof f);
  }
  bytes.resize(n * sizeof(float));
}

template <typename T>
VoxelType narrowAll(const std::filesystem::path& path, const NrrdHeader& h, std::vector<std::vector<std::byte>>& parts) {
  StoredValueRange range;
  for (const auto& p : parts) scanStoredValues<T>(p, range);
  const auto to = narrowTypeFor(range);
  if (!to)
    fail(path, "holds " + h.type + " values from " + std::to_string(static_cast<long long>(range.lo)) + " to " +
                   std::to_string(static_cast<long long>(range.hi)) +
                   ", beyond int16, uint16 and uint32; they are not read as float32, which would change large "
                   "integers");
  for (auto& p : parts) narrowInPlace<T>(p, *to);
  return *to;
}

}  // namespace

std::string nrrdShapeText(const NrrdHeader& h) {
  std::string s;
  for (std::size_t a = 0; a < h.sizes.size(); ++a) s += (a ? "x" : "") + std::to_string(h.sizes[a]);
  return s + " " + h.type;
}

std::vector<std::vector<std::byte>> readNrrdVoxels(const std::filesystem::path& headerPath, const NrrdHeader& h,
                                                   std::size_t parts, const NrrdPart* part) {
  const auto totalOpt = io::checkedProduct({h.voxelCount(), h.typeSize});
  if (!totalOpt) fail(headerPath, "header says " + nrrdShapeText(h) + ": more than 2^64 bytes");
  const std::uint64_t total = *totalOpt;
  if (parts == 0 || total % parts != 0) throw std::logic_error("readNrrdVoxels: parts do not divide the data");
  const std::uint64_t partBytes = total / parts;
  // int8 becomes int16 in a second buffer; everything else converts in place.
  // Checked after what the file can hold, which says more about a lying header.
  const std::uint64_t kept = part ? static_cast<std::uint64_t>(part->box.voxels()) * h.typeSize * parts : total;
  const std::uint64_t peak = h.type == "int8" ? kept * 3 : kept;
  const auto checkMemory = [&] { io::checkAllocation(headerPath, peak, nrrdShapeText(h) + " voxels"); };

  std::uint64_t start = h.lineSkip > 0 ? afterLines(headerPath, h) : h.dataOffset;
  std::vector<std::vector<std::byte>> out;
  if (!h.gzip) {
    InputFile file(h.dataFile, "NRRD data file");
    const std::uint64_t size = file.size();
    if (h.byteSkip == -1) {
      if (size < total || size - total < start)
        fail(headerPath, "'byte skip: -1' (the voxels end the file) but " + h.dataFile.filename().string() + " holds " +
                             io::formatByteCount(size > start ? size - start : 0) + " after the header, fewer than the " +
                             io::formatByteCount(total) + " of " + nrrdShapeText(h));
      start = size - total;
    } else {
      start += static_cast<std::uint64_t>(h.byteSkip);
    }
    const auto needed = io::checkedSum(start, total);
    if (!needed || size < *needed)
      fail(headerPath, claim(h, total, start) + " but " +
                           (h.detached ? h.dataFile.filename().string() : std::string("the file")) + " holds only " +
                           io::formatByteCount(size > start ? size - start : 0) + " of voxels");
    checkMemory();
    std::istream& in = file.stream();
    in.seekg(static_cast<std::streamoff>(start));
    if (part) {
      out = readBoxOfSteps(headerPath, sequentialBytes(in), part->dims, h.typeSize, static_cast<int>(parts), part->box);
    } else {
      for (std::size_t p = 0; p < parts; ++p) {
        out.push_back(io::voxelBuffer(static_cast<std::size_t>(partBytes)));
        in.read(reinterpret_cast<char*>(out.back().data()), static_cast<std::streamsize>(partBytes));
        if (static_cast<std::uint64_t>(in.gcount()) != partBytes)
          fail(headerPath, h.dataFile.filename().string() + " ended while its voxels were read (did it change?)");
      }
    }
  } else {
    io::GzipReader in(h.dataFile, io::GzipReader::Format::ZlibOrGzip, start);
    const std::uint64_t compressedBytes = in.fileSize() - start;
    const std::uint64_t wanted = total + static_cast<std::uint64_t>(h.byteSkip);
    if (wanted > compressedBytes * kMaxDeflateRatio + 65536)
      fail(headerPath, claim(h, total, start) + " but " + io::formatByteCount(compressedBytes) +
                           " of gzip data cannot hold that much (lying header)");
    checkMemory();
    if (in.skip(static_cast<std::size_t>(h.byteSkip)) < static_cast<std::uint64_t>(h.byteSkip))
      fail(headerPath, "'byte skip: " + std::to_string(h.byteSkip) + "' is more than the gzip data holds");
    if (part) {
      const SequentialBytes source{[&](std::uint64_t n) -> std::uint64_t { return in.skip(static_cast<std::size_t>(n)); },
                                   [&](std::byte* dst, std::size_t n) { return in.read(dst, n); }};
      out = readBoxOfSteps(headerPath, source, part->dims, h.typeSize, static_cast<int>(parts), part->box);
    } else {
      for (std::size_t p = 0; p < parts; ++p) {
        std::vector<std::byte> buffer;
        std::uint64_t produced = 0;
        while (produced < partBytes) {
          // Grows only as data arrives, so a lying header costs no more than
          // the stream holds.
          io::resizeVoxelBuffer(buffer, static_cast<std::size_t>(std::min<std::uint64_t>(
                                          partBytes, std::max<std::uint64_t>(2 * produced, std::uint64_t{1} << 24))));
          const std::size_t want = buffer.size() - static_cast<std::size_t>(produced);
          const std::size_t got = in.read(buffer.data() + produced, want);
          produced += got;
          if (got < want) break;
        }
        if (produced < partBytes) {
          const std::uint64_t have = p * partBytes + produced;
          fail(headerPath, claim(h, total, start) + " but the gzip data holds only " + io::formatByteCount(have) +
                               " of voxels" + (in.truncated() ? " (the gzip stream is cut off)" : ""));
        }
        out.push_back(std::move(buffer));
      }
    }
  }
  if (io::needsSwap(h.bigEndian))
    for (auto& p : out) io::swapBytesInPlace(p, h.typeSize);
  return out;
}

VoxelType convertNrrdVoxels(const std::filesystem::path& headerPath, const NrrdHeader& h,
                            std::vector<std::vector<std::byte>>& parts) {
  const std::string& t = h.type;
  if (t == "uint8") return VoxelType::UInt8;
  if (t == "int16") return VoxelType::Int16;
  if (t == "uint16") return VoxelType::UInt16;
  if (t == "float") return VoxelType::Float32;
  if (t == "int8") {
    for (auto& p : parts) {
      std::vector<std::byte> wide = io::voxelBuffer(p.size() * 2);
      for (std::size_t i = 0; i < p.size(); ++i) {
        const auto v = static_cast<std::int16_t>(static_cast<std::int8_t>(p[i]));
        std::memcpy(wide.data() + 2 * i, &v, 2);
      }
      p = std::move(wide);
    }
    return VoxelType::Int16;
  }
  if (t == "int32") return narrowAll<std::int32_t>(headerPath, h, parts);
  if (t == "uint32") return narrowAll<std::uint32_t>(headerPath, h, parts);
  if (t == "int64") return narrowAll<std::int64_t>(headerPath, h, parts);
  if (t == "uint64") return narrowAll<std::uint64_t>(headerPath, h, parts);
  if (t == "double") {
    for (auto& p : parts) doubleToFloat<double>(headerPath, p);
    return VoxelType::Float32;
  }
  throw std::logic_error("convertNrrdVoxels: type " + t + " without conversion");
}

}  // namespace voxflow
