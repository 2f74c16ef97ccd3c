#include "medical_io/dicom/dicom_rle.h"

#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

#include "voxflow/io/byte_order.h"

namespace voxflow {
namespace {

std::uint32_t littleU32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return b[0] | (b[1] << 8u) | (b[2] << 16u) | (std::uint32_t{b[3]} << 24);
}

// PackBits: a control byte n then n + 1 literal bytes (n 0..127), or one
// byte repeated 1 - n times (n -127..-1); -128 is no operation. Returns the
// bytes written (at most `want`: a segment may end with a padding byte), or
// nullopt where a run would pass `want` or the end of the segment.
std::optional<std::size_t> unpackBits(const unsigned char* in, std::size_t length, unsigned char* out,
                                      std::size_t want) {
  std::size_t i = 0, o = 0;
  while (i < length && o < want) {
    const int n = static_cast<signed char>(in[i++]);
    if (n >= 0) {
      const std::size_t count = static_cast<std::size_t>(n) + 1;
      if (count > length - i || count > want - o) return std::nullopt;
      std::memcpy(out + o, in + i, count);
      i += count;
      o += count;
    } else if (n != -128) {
      const std::size_t count = static_cast<std::size_t>(1 - n);
      if (i >= length || count > want - o) return std::nullopt;
      std::memset(out + o, in[i++], count);
      o += count;
    }
  }
  return o;
}

}  // namespace

void decodeRleFrame(const char* bytes, std::size_t length, std::size_t pixels, int samples, int bytesPerSample,
                    char* out, const std::string& where) {
  const std::uint32_t segments = static_cast<std::uint32_t>(samples * bytesPerSample);
  if (segments < 1 || segments > 15) throw std::runtime_error(where + ": RLE holds at most 15 segments");
  if (!bytes || length < 64) throw std::runtime_error(where + " has no 64-byte RLE header");
  if (littleU32(bytes) != segments)
    throw std::runtime_error(where + " has " + std::to_string(littleU32(bytes)) + " RLE segments, not " +
                             std::to_string(segments) + " (" + std::to_string(samples) + " samples of " +
                             std::to_string(bytesPerSample * 8) + " bits)");
  std::vector<std::uint32_t> start(segments + 1);
  for (std::uint32_t k = 0; k < segments; ++k) {
    start[k] = littleU32(bytes + 4 * (k + 1));
    if ((k == 0 && start[k] != 64) || (k > 0 && start[k] <= start[k - 1]) || start[k] >= length)
      throw std::runtime_error(where + ": RLE segment " + std::to_string(k + 1) + " starts outside the fragment");
  }
  start[segments] = static_cast<std::uint32_t>(length);
  std::vector<unsigned char> plane(pixels);
  const bool little = !io::needsSwap(false);  // machine order: little endian puts the low byte first
  for (std::uint32_t k = 0; k < segments; ++k) {
    const auto got = unpackBits(reinterpret_cast<const unsigned char*>(bytes) + start[k], start[k + 1] - start[k],
                                plane.data(), pixels);
    if (!got || *got != pixels)
      throw std::runtime_error(where + ": RLE segment " + std::to_string(k + 1) +
                               (got ? " decodes to " + std::to_string(*got) + " bytes" : " runs past its end") +
                               " for " + std::to_string(pixels) + " pixels");
    // Segment k is byte (k % bytesPerSample) of sample (k / bytesPerSample),
    // counted from the most significant byte.
    const int sample = static_cast<int>(k) / bytesPerSample;
    const int fromTop = static_cast<int>(k) % bytesPerSample;
    const int byte = little ? bytesPerSample - 1 - fromTop : fromTop;
    const std::size_t stride = static_cast<std::size_t>(samples * bytesPerSample);
    char* dest = out + static_cast<std::size_t>(sample * bytesPerSample + byte);
    for (std::size_t i = 0; i < pixels; ++i) dest[i * stride] = static_cast<char>(plane[i]);
  }
}

}  // namespace voxflow
