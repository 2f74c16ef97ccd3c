#include "medical_io/dicom/dicom_pixels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace voxflow {
namespace {

template <typename T>
T loadAs(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// The stored value: the low Bits Stored bits, sign-extended from the highest
// of them for signed pixels (bits above may hold overlays or garbage; GDCM's
// decoder clears them the same way, so its output passes through unchanged).
double storedValue(const char* p, const DicomPixelFormat& f) {
  std::uint32_t raw = 0;
  switch (f.bitsAllocated) {
    case 8: raw = loadAs<std::uint8_t>(p); break;
    case 16: raw = loadAs<std::uint16_t>(p); break;
    default: raw = loadAs<std::uint32_t>(p); break;
  }
  const int bits = std::clamp(f.bitsStored, 1, f.bitsAllocated);
  if (bits < 32) raw &= (std::uint32_t{1} << bits) - 1u;
  if (!f.isSigned) return static_cast<double>(raw);
  const std::uint32_t sign = std::uint32_t{1} << (bits - 1);
  return raw & sign ? static_cast<double>(raw) - std::ldexp(1.0, bits) : static_cast<double>(raw);
}

template <typename Out>
void storeAs(std::byte* p, double v) {
  const Out o = static_cast<Out>(v);
  std::memcpy(p, &o, sizeof o);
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
  const std::size_t in = static_cast<std::size_t>(f.bitsAllocated / 8);
  for (std::size_t i = 0; i < count; ++i) {
    const double v = storedValue(stored + i * in, f) * r.slope + r.intercept;
    switch (type) {
      case VoxelType::UInt8: storeAs<std::uint8_t>(out + i, v); break;
      case VoxelType::Int16: storeAs<std::int16_t>(out + 2 * i, v); break;
      case VoxelType::UInt16: storeAs<std::uint16_t>(out + 2 * i, v); break;
      case VoxelType::Float32: storeAs<float>(out + 4 * i, v); break;
    }
  }
}

}  // namespace voxflow
