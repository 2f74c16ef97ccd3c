#include "medical_io/dicom/dicom_native.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "voxflow/io/byte_order.h"
#include "medical_io/dicom/dicom_decode.h"
#include "voxflow/io/size_limits.h"

namespace voxflow {
namespace {

template <typename T, typename Swap>
void swapEach(char* p, std::size_t bytes, Swap swap) {
  for (std::size_t i = 0; i + sizeof(T) <= bytes; i += sizeof(T)) {
    T v;
    std::memcpy(&v, p + i, sizeof v);
    v = swap(v);
    std::memcpy(p + i, &v, sizeof v);
  }
}

void swapInPlace(char* p, std::size_t bytes, std::size_t unit) {
  if (unit == 2) swapEach<std::uint16_t>(p, bytes, [](std::uint16_t v) { return __builtin_bswap16(v); });
  if (unit == 4) swapEach<std::uint32_t>(p, bytes, [](std::uint32_t v) { return __builtin_bswap32(v); });
}

// The bytes to reverse as one. A big endian file's OW value is a run of
// 16-bit words each stored most significant byte first (PS3.5 7.3), so
// 8-bit pixels swap in pairs and 16-bit pixels each. A 32-bit pixel cell is
// stored most significant byte first as a whole, as pydicom and dcmtk read
// it (the RT Dose files of pydicom's test data: 1.254e6 Gy scaled, not
// 4.29e9); GDCM's writer instead swaps such a cell word by word, which this
// reader does not follow. 0: a layout this path leaves to GDCM (a big
// endian value of wider pixels that is not OW).
std::size_t swapUnit(const io::DicomPixelDataSpan& span, const DicomPixelFormat& format) {
  if (!io::needsSwap(span.bigEndian)) return 1;
  if (span.words) return format.bitsAllocated == 32 ? 4 : 2;
  return format.bitsAllocated == 8 ? 1 : 0;
}

}  // namespace

bool nativeFramesReadable(const io::DicomPixelDataSpan& span, const DicomPixelFormat& format, std::size_t frameBytes) {
  const std::size_t unit = swapUnit(span, format);
  return !span.encapsulated && unit != 0 && frameBytes % unit == 0;
}

DicomNativePixels::DicomNativePixels(const std::filesystem::path& file, const io::DicomPixelDataSpan& span,
                                     const DicomPixelFormat& format, int columns, int rows, std::size_t frames)
    : file_(file), span_(span), swapUnit_(swapUnit(span, format)) {
  const auto frame = io::checkedProduct({static_cast<std::uint64_t>(columns), static_cast<std::uint64_t>(rows),
                                         static_cast<std::uint64_t>(format.bitsAllocated / 8)});
  const auto want = frame ? io::checkedProduct({*frame, frames}) : std::nullopt;
  if (!want) throw std::runtime_error(file.string() + ": the pixels' size overflows");
  // The same refusal, in the same words, as the GDCM path's.
  if (span.length < *want) {
    throw std::runtime_error(file.string() + ": holds " + std::to_string(span.length) +
                             " bytes of pixels, its header says " + std::to_string(*want) +
                             (frames > 1 ? " (" + std::to_string(frames) + " frames)" : ""));
  }
  frameBytes_ = static_cast<std::size_t>(*frame);
  in_.open(file, std::ios::binary);
  if (!in_) throw std::runtime_error(file.string() + ": cannot open the file");
}

void DicomNativePixels::readFrames(std::size_t first, std::size_t count, char* out) {
  const std::size_t bytes = count * frameBytes_;
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(span_.offset + first * frameBytes_));
  in_.read(out, static_cast<std::streamsize>(bytes));
  if (!in_ || static_cast<std::size_t>(in_.gcount()) != bytes) {
    throw std::runtime_error(file_.string() + ": cannot read " +
                             (count == 1 ? "frame " + std::to_string(first + 1) : std::to_string(count) + " frames") +
                             " of its pixel data");
  }
  swapInPlace(out, bytes, swapUnit_);
}

void DicomNativePixels::readFrame(std::size_t f, char* out) { readFrames(f, 1, out); }

bool copyNativePixels(const std::filesystem::path& file, const std::optional<io::DicomPixelDataSpan>& span,
                      const DicomPixelFormat& format, int columns, int rows, std::size_t frames, char* out) {
  if (!span) return false;
  const std::uint64_t bytes = static_cast<std::uint64_t>(columns) * static_cast<std::uint64_t>(rows) * frames *
                              static_cast<std::uint64_t>(format.bitsAllocated / 8);
  if (!nativeFramesReadable(*span, format, static_cast<std::size_t>(bytes))) return false;
  DicomNativePixels native(file, *span, format, columns, rows, frames);  // refuses a short value, an overflow
  native.readFrames(0, frames, out);
  return true;
}

void storedDicomPixels(const std::filesystem::path& file, const std::optional<io::DicomPixelDataSpan>& span,
                       const DicomPixelFormat& format, int columns, int rows, std::size_t frames,
                       std::vector<char>& out) {
  if (span && !span->encapsulated) {
    const std::uint64_t bytes = static_cast<std::uint64_t>(columns) * static_cast<std::uint64_t>(rows) * frames *
                                static_cast<std::uint64_t>(format.bitsAllocated / 8);
    // Not more than the value holds: a header that claims more is refused
    // by the copy, not allocated first.
    if (bytes <= span->length) {
      out.resize(static_cast<std::size_t>(bytes));
      if (copyNativePixels(file, span, format, columns, rows, frames, out.data())) return;
    }
  }
  out = decodeDicomPixels(file, format, columns, rows, frames, span);
}

}  // namespace voxflow
