#pragma once
// Native (uncompressed) DICOM pixel data copied straight from the file,
// where the pre-scan (dicom_prescan.h) found its value: no second parse of
// the data set. Implicit and explicit VR little endian and explicit VR big
// endian take this path; the bytes are put in the machine's byte order as
// GDCM's decoder does (a big endian OW value word by word, see
// dicom_native.cpp). Encapsulated
// (compressed) pixel data, deflated data sets and files whose walk the
// pre-scan could not finish have no span and are GDCM's (dicom_decode.h).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "medical_io/dicom/dicom_pixels.h"
#include "medical_io/dicom/dicom_prescan.h"

namespace voxflow {

// The frames of one file's native pixel data, read one at a time.
class DicomNativePixels {
 public:
  // Throws naming the file when the value holds fewer bytes than `frames`
  // frames of `columns` x `rows` pixels of `format`, or cannot be opened.
  DicomNativePixels(const std::filesystem::path& file, const io::DicomPixelDataSpan& span,
                    const DicomPixelFormat& format, int columns, int rows, std::size_t frames);
  std::size_t frameBytes() const { return frameBytes_; }
  // Frame `f` (from 0) as stored values in the machine's byte order, into
  // `out` (frameBytes() bytes).
  void readFrame(std::size_t f, char* out);
  // Frames [first, first + count) at once.
  void readFrames(std::size_t first, std::size_t count, char* out);

 private:
  std::filesystem::path file_;
  io::DicomPixelDataSpan span_;
  std::size_t frameBytes_ = 0, swapUnit_ = 1;
  std::ifstream in_;
};

// Whether the native path can read frames of `frameBytes` bytes from `span`
// (big endian words need whole words per frame, and wider pixels in big
// endian must be in OW words).
bool nativeFramesReadable(const io::DicomPixelDataSpan& span, const DicomPixelFormat& format, std::size_t frameBytes);

// Copies `frames` frames of native pixels into `out` (their bytes) where
// `span` is given and usable; false where it is not (GDCM's to decode).
// Throws as DicomNativePixels does.
bool copyNativePixels(const std::filesystem::path& file, const std::optional<io::DicomPixelDataSpan>& span,
                      const DicomPixelFormat& format, int columns, int rows, std::size_t frames, char* out);

// One file's stored pixels, `frames` frames: copied from the file where the
// pre-scan gave a usable span, else decoded by GDCM (dicom_decode.h). Into
// `out`, resized to the frames' bytes. The one place that chooses.
void storedDicomPixels(const std::filesystem::path& file, const std::optional<io::DicomPixelDataSpan>& span,
                       const DicomPixelFormat& format, int columns, int rows, std::size_t frames,
                       std::vector<char>& out);

}  // namespace voxflow
