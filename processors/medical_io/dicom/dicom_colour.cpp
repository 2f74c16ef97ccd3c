#include "medical_io/dicom/dicom_colour.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "medical_io/dicom/dicom_decode.h"
#include "medical_io/dicom/dicom_native.h"
#include "voxflow/io/size_limits.h"

namespace voxflow {
namespace {

bool isColourInterpretation(const std::string& pi) {
  return pi == "RGB" || pi.rfind("YBR", 0) == 0 || pi == "HSV" || pi == "ARGB" || pi == "CMYK";
}

unsigned sampleAt(const char* p, int bytesPerSample) {
  if (bytesPerSample == 1) return static_cast<unsigned char>(*p);
  std::uint16_t v;
  std::memcpy(&v, p, 2);
  return v;
}

void putSample(char* p, int bytesPerSample, unsigned v) {
  if (bytesPerSample == 1) {
    *p = static_cast<char>(v);
  } else {
    const auto w = static_cast<std::uint16_t>(v);
    std::memcpy(p, &w, 2);
  }
}

}  // namespace

std::optional<DicomColour> dicomColourOf(const std::string& where, int samplesPerPixel, const std::string& photometric,
                                         int planarConfiguration, const DicomPixelFormat& format) {
  if (samplesPerPixel == 1) {
    if (isColourInterpretation(photometric))
      throw std::runtime_error(where + ": Photometric Interpretation " + photometric +
                               " needs 3 samples per pixel, but Samples per Pixel is 1");
    return std::nullopt;
  }
  if (samplesPerPixel != 3)
    throw std::runtime_error(where + ": Samples per Pixel is " + std::to_string(samplesPerPixel) +
                             "; Voxflow reads 1 (greyscale) or 3 (RGB, YBR_FULL, YBR_FULL_422)");
  if (photometric.empty())
    throw std::runtime_error(where + ": 3 samples per pixel but no Photometric Interpretation");
  DicomColour c;
  c.photometric = photometric;
  if (photometric == "RGB") c.model = DicomColourModel::Rgb;
  else if (photometric == "YBR_FULL") c.model = DicomColourModel::YbrFull;
  else if (photometric == "YBR_FULL_422") c.model = DicomColourModel::YbrFull422;
  else if (photometric.rfind("MONOCHROME", 0) == 0 || photometric == "PALETTE COLOR")
    throw std::runtime_error(where + ": Photometric Interpretation " + photometric +
                             " has 1 sample per pixel, but Samples per Pixel is 3");
  else
    throw std::runtime_error(where + ": colour pixels of Photometric Interpretation " + photometric +
                             "; Voxflow reads RGB, YBR_FULL and YBR_FULL_422");
  if (planarConfiguration != 0 && planarConfiguration != 1)
    throw std::runtime_error(where + ": Planar Configuration " + std::to_string(planarConfiguration) +
                             " (it is 0 or 1)");
  c.planar = planarConfiguration == 1;
  if (format.isSigned)
    throw std::runtime_error(where + ": signed colour samples (Pixel Representation 1); colour is unsigned");
  if (format.bitsAllocated != 8 && format.bitsAllocated != 16)
    throw std::runtime_error(where + ": " + std::to_string(format.bitsAllocated) +
                             "-bit colour samples; Voxflow holds 8- and 16-bit colour (uint8, uint16)");
  if (c.model != DicomColourModel::Rgb && format.bitsAllocated != 8)
    throw std::runtime_error(where + ": " + photometric + " with " + std::to_string(format.bitsAllocated) +
                             "-bit samples; YBR is read with 8-bit samples");
  return c;
}

std::size_t storedSamplesPerPixel(const DicomColour& colour) {
  return colour.model == DicomColourModel::YbrFull422 ? 2 : 3;
}

void ybrFullToRgb(unsigned y, unsigned cb, unsigned cr, unsigned char rgb[3]) {
  // The inverse of PS3.3 C.7.6.3.1.2's Y = .299R + .587G + .114B,
  // Cb = (B - Y) / 1.772 + 128, Cr = (R - Y) / 1.402 + 128.
  const double Y = y, Cb = static_cast<double>(cb) - 128.0, Cr = static_cast<double>(cr) - 128.0;
  const double r = Y + 1.402 * Cr;
  const double g = Y - (0.114 * 1.772 / 0.587) * Cb - (0.299 * 1.402 / 0.587) * Cr;
  const double b = Y + 1.772 * Cb;
  const auto level = [](double v) { return static_cast<unsigned char>(std::clamp(std::floor(v + 0.5), 0.0, 255.0)); };
  rgb[0] = level(r);
  rgb[1] = level(g);
  rgb[2] = level(b);
}

bool jpegStreamIsYcbcr(const unsigned char* b, std::size_t n) {
  bool jfif = false;
  int adobeTransform = -1;
  std::size_t i = 2;
  if (n < 4 || b[0] != 0xFF || b[1] != 0xD8) return false;  // no SOI
  while (i + 4 <= n) {
    if (b[i] != 0xFF) return false;  // markers follow one another up to the scan
    const unsigned marker = b[i + 1];
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    const std::size_t length = (static_cast<std::size_t>(b[i + 2]) << 8) | b[i + 3];
    if (length < 2 || i + 2 + length > n) return false;
    const unsigned char* seg = b + i + 4;
    const std::size_t segLength = length - 2;
    if (marker == 0xE0 && segLength >= 5 && std::memcmp(seg, "JFIF\0", 5) == 0) jfif = true;
    if (marker == 0xEE && segLength >= 12 && std::memcmp(seg, "Adobe", 5) == 0) adobeTransform = seg[11];
    // Start of frame (baseline, extended, progressive, lossless): the ids.
    if ((marker >= 0xC0 && marker <= 0xC3) || (marker >= 0xC5 && marker <= 0xC7) || (marker >= 0xC9 && marker <= 0xCB) ||
        (marker >= 0xCD && marker <= 0xCF)) {
      if (segLength < 6 || seg[5] != 3 || segLength < 6 + 9u) return false;
      if (jfif) return true;
      if (adobeTransform >= 0) return adobeTransform == 1;
      return seg[6] == 1 && seg[9] == 2 && seg[12] == 3;
    }
    if (marker == 0xDA) return false;  // a scan before any frame header
    i += 2 + length;
  }
  return false;
}

void colourFrameToRgb(const char* stored, std::size_t pixels, int columns, int bytesPerSample,
                      const DicomColour& colour, char* out) {
  const std::size_t b = static_cast<std::size_t>(bytesPerSample);
  if (colour.model == DicomColourModel::YbrFull422) {
    // Y1 Y2 Cb Cr for each two pixels of a row, the pair sharing its chroma
    // (colourDicomFrames refuses odd rows, so pairs never cross rows).
    if (columns % 2) throw std::invalid_argument("YBR_FULL_422 rows of an odd number of pixels");
    for (std::size_t i = 0; i + 1 < pixels; i += 2) {
      const unsigned char* q = reinterpret_cast<const unsigned char*>(stored) + i * 2;
      unsigned char rgb[3];
      ybrFullToRgb(q[0], q[2], q[3], rgb);
      std::memcpy(out + i * 3, rgb, 3);
      ybrFullToRgb(q[1], q[2], q[3], rgb);
      std::memcpy(out + (i + 1) * 3, rgb, 3);
    }
    return;
  }
  for (std::size_t i = 0; i < pixels; ++i) {
    unsigned s[3];
    for (std::size_t c = 0; c < 3; ++c)
      s[c] = sampleAt(stored + (colour.planar ? (c * pixels + i) : (i * 3 + c)) * b, bytesPerSample);
    if (colour.model == DicomColourModel::YbrFull) {
      unsigned char rgb[3];
      ybrFullToRgb(s[0], s[1], s[2], rgb);
      for (std::size_t c = 0; c < 3; ++c) s[c] = rgb[c];
    }
    for (std::size_t c = 0; c < 3; ++c) putSample(out + (i * 3 + c) * b, bytesPerSample, s[c]);
  }
}

std::vector<char> colourDicomFrames(const std::filesystem::path& file, const std::optional<io::DicomPixelDataSpan>& span,
                                    const DicomPixelFormat& format, const DicomColour& colour, int columns, int rows,
                                    std::size_t frames) {
  const std::size_t pixels = static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
  const int bytes = format.bitsAllocated / 8;
  const auto outBytes = io::checkedProduct({pixels, frames, 3, static_cast<std::uint64_t>(bytes)});
  if (!outBytes) throw std::runtime_error(file.string() + ": the pixels' size overflows");
  const std::size_t frameOut = pixels * 3 * static_cast<std::size_t>(bytes);
  // A native frame is `stored` samples a pixel, read as a row of
  // columns * stored cells (dicom_native.h swaps big endian cells alike).
  const int stored = static_cast<int>(storedSamplesPerPixel(colour));
  const std::size_t frameStored = pixels * static_cast<std::size_t>(stored * bytes);
  if (span && !span->encapsulated && nativeFramesReadable(*span, format, frameStored)) {
    if (colour.model == DicomColourModel::YbrFull422 && columns % 2)
      throw std::runtime_error(file.string() + ": YBR_FULL_422 with an odd number of columns (" +
                               std::to_string(columns) + "); its pixels come in pairs along a row");
    DicomNativePixels native(file, *span, format, columns * stored, rows, frames);  // refuses a short value
    io::checkAllocation(file, *outBytes + frameStored, "the colour frames");
    std::vector<char> out(*outBytes), frame(frameStored);
    for (std::size_t f = 0; f < frames; ++f) {
      native.readFrame(f, frame.data());
      colourFrameToRgb(frame.data(), pixels, columns, bytes, colour, out.data() + f * frameOut);
    }
    return out;
  }
  DicomColour decoded;
  std::vector<char> in = decodeDicomColourPixels(file, format, colour, columns, rows, frames, span, decoded);
  if (!decoded.planar && decoded.model == DicomColourModel::Rgb) {
    in.resize(*outBytes);
    return in;
  }
  io::checkAllocation(file, 2 * *outBytes, "the colour frames, decoded and converted");
  std::vector<char> out(*outBytes);
  for (std::size_t f = 0; f < frames; ++f)
    colourFrameToRgb(in.data() + f * frameOut, pixels, columns, bytes, decoded, out.data() + f * frameOut);
  return out;
}

}  // namespace voxflow
