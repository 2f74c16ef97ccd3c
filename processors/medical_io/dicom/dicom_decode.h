#pragma once
// The pixel data of one DICOM file, decoded by GDCM as its transfer syntax
// says into stored values, frame after frame: compressed (encapsulated)
// pixel data and deflated data sets; native pixel data the pre-scan found
// is copied from the file without GDCM (dicom_native.h), which chooses.
//
// The image is described to GDCM from the header values Voxflow read
// (size, frames, pixel format), not by gdcm::ImageReader: that one also
// works out the geometry itself (spacing, origin, the functional groups of
// enhanced files) and asserts, aborting the process, on attributes it does
// not expect (fuzz/corpus/dicom/regression-enhanced-geometry.dcm), and the
// geometry is Voxflow's own anyway (dicom_geometry.h, dicom_frames.h).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "medical_io/dicom/dicom_colour.h"
#include "medical_io/dicom/dicom_pixels.h"
#include "medical_io/dicom/dicom_prescan.h"

namespace voxflow {

// `frames` frames of `columns` x `rows` pixels of `format`; throws naming the
// file when its pixel data is missing, of another format or shorter than
// that. The file's bytes are released before decoding.
//
// Where the pre-scan found encapsulated pixel data (`span`, with the file's
// transfer syntax), GDCM is handed that element's fragments alone, read
// from there, not the whole data set (whose header the reader scanned
// already, Bits Allocated included); else it reads the whole file.
std::vector<char> decodeDicomPixels(const std::filesystem::path& file, const DicomPixelFormat& format, int columns,
                                    int rows, std::size_t frames,
                                    const std::optional<io::DicomPixelDataSpan>& span = std::nullopt);

// The same for colour pixels (dicom_colour.h): 3 samples a pixel. `decoded`
// is set to the layout of what comes back, as the decoder reports it (a
// JPEG's YBR_FULL_422 comes back upsampled, interleaved). RLE Lossless is
// decoded by dicom_rle.h, into interleaved samples of the file's colour
// model.
std::vector<char> decodeDicomColourPixels(const std::filesystem::path& file, const DicomPixelFormat& format,
                                          const DicomColour& colour, int columns, int rows, std::size_t frames,
                                          const std::optional<io::DicomPixelDataSpan>& span, DicomColour& decoded);

}  // namespace voxflow
