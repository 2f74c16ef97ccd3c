#include "medical_io/dicom/dicom_pixels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace voxflow {
namespace {

template <typename T>
T loadAs(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <typename Out>
void storeAs(std::byte* p, double v) {
  const Out o = static_cast<Out>(v);
  std::memcpy(p, &o, sizeof o);
}

// The stored value: the low Bits Stored bits (`mask`), sign-extended from
// the highest of them (`sign`) for signed pixels (bits above may hold
// overlays or garbage; GDCM's decoder clears them the same way, so its
// output passes through unchanged).
template <typename In>
std::int64_t storedInteger(const char* p, std::uint32_t mask, std::uint32_t sign, bool isSigned) {
  const std::uint32_t raw = static_cast<std::uint32_t>(loadAs<In>(p)) & mask;
  if (isSigned && (raw & sign)) return static_cast<std::int64_t>(raw) - 2 * static_cast<std::int64_t>(sign);
  return raw;
}

// The loop for one stored and one output type. Integer outputs under an
// integral intercept and slope 1 (the usual case: CT, MR) add integers; the
// output type was chosen so the sums fit, and static_cast of the double the
// general path computes gives the very same values. Anything else goes
// through doubles.
template <typename In, typename Out>
void rescaleAs(const char* stored, std::size_t count, const DicomPixelFormat& f, DicomRescale r, std::byte* out) {
  const int bits = std::clamp(f.bitsStored, 1, f.bitsAllocated);
  const std::uint32_t mask = bits < 32 ? (std::uint32_t{1} << bits) - 1u : ~std::uint32_t{0};
  const std::uint32_t sign = std::uint32_t{1} << (bits - 1);
  constexpr bool integerOut = !std::is_floating_point_v<Out>;
  if (integerOut && r.slope == 1.0 && r.intercept == std::floor(r.intercept) && std::abs(r.intercept) < 1e9) {
    const auto intercept = static_cast<std::int64_t>(r.intercept);
    for (std::size_t i = 0; i < count; ++i) {
      const Out o = static_cast<Out>(storedInteger<In>(stored + i * sizeof(In), mask, sign, f.isSigned) + intercept);
      std::memcpy(out + i * sizeof(Out), &o, sizeof o);
    }
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const double v =
        static_cast<double>(storedInteger<In>(stored + i * sizeof(In), mask, sign, f.isSigned)) * r.slope + r.intercept;
    storeAs<Out>(out + i * sizeof(Out), v);
  }
}

template <typename In>
void rescaleFrom(const char* stored, std::size_t count, const DicomPixelFormat& f, DicomRescale r, VoxelType type,
                 std::byte* out) {
  switch (type) {
    case VoxelType::UInt8: rescaleAs<In, std::uint8_t>(stored, count, f, r, out); break;
    case VoxelType::Int16: rescaleAs<In, std::int16_t>(stored, count, f, r, out); break;
    case VoxelType::UInt16: rescaleAs<In, std::uint16_t>(stored, count, f, r, out); break;
    case VoxelType::Float32: rescaleAs<In, float>(stored, count, f, r, out); break;
    case VoxelType::UInt32: rescaleAs<In, std::uint32_t>(stored, count, f, r, out); break;  // not chosen for DICOM
  }
}

}  // namespace

std::string DicomPixelFormat::storedName() const {
  return std::string(isSigned ? "int" : "uint") + std::to_string(bitsAllocated);
}

VoxelType dicomVoxelType(const DicomPixelFormat& f, const std::vector<DicomRescale>& rescales) {
  const DicomRescale r = rescales.empty() ? DicomRescale{} : rescales.front();
  const bool same = std::all_of(rescales.begin(), rescales.end(), [&](const DicomRescale& x) { return x == r; });
  const bool integral = same && r.slope == std::floor(r.slope) && r.intercept == std::floor(r.intercept);
  if (!integral || f.bitsAllocated > 16) return VoxelType::Float32;
  const double lo = f.isSigned ? -std::ldexp(1.0, f.bitsStored - 1) : 0.0;
  const double hi = f.isSigned ? std::ldexp(1.0, f.bitsStored - 1) - 1.0 : std::ldexp(1.0, f.bitsStored) - 1.0;
  const double a = lo * r.slope + r.intercept, b = hi * r.slope + r.intercept;
  const double rlo = std::min(a, b), rhi = std::max(a, b);
  if (rlo >= 0 && rhi <= 255) return VoxelType::UInt8;
  if (rlo >= -32768 && rhi <= 32767) return VoxelType::Int16;
  if (rlo >= 0 && rhi <= 65535) return VoxelType::UInt16;
  return VoxelType::Float32;
}

void rescalePixels(const char* stored, std::size_t count, const DicomPixelFormat& f, DicomRescale r, VoxelType type,
                   std::byte* out) {
  switch (f.bitsAllocated) {
    case 8: rescaleFrom<std::uint8_t>(stored, count, f, r, type, out); break;
    case 16: rescaleFrom<std::uint16_t>(stored, count, f, r, type, out); break;
    default: rescaleFrom<std::uint32_t>(stored, count, f, r, type, out); break;
  }
}

}  // namespace voxflow
