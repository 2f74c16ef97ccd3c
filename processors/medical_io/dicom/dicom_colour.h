#pragma once
// Colour DICOM images: RGB, YBR_FULL and YBR_FULL_422 pixels (Samples per
// Pixel 3), in either Planar Configuration, become a Volume of 3 channels,
// r, g, b interleaved per voxel (8-bit samples as uint8, 16-bit as uint16).
//
//  - YBR is converted to RGB here, with the full-range equations of PS3.3
//    C.7.6.3.1.2 (Kr 0.299, Kb 0.114, chroma centred on 128), rounded to the
//    nearest level and clamped to 0..255, as pydicom's convert_color_space
//    does. GDCM's JPEG decoder hands back the YCbCr samples as stored (it
//    does not convert; neither does pydicom with Pillow), so compressed and
//    uncompressed YBR take the same conversion.
//  - YBR_FULL_422 stores one Cb and one Cr per two pixels of a row
//    (Y1 Y2 Cb Cr): uncompressed, each pair shares its chroma, as the
//    standard says; JPEG decoders upsample it themselves.
//  - A JPEG whose Photometric Interpretation says RGB but whose stream says
//    its three components are YCbCr is converted as YBR_FULL: GDCM's own
//    lossy JPEG writer makes such files (pydicom's
//    SC_rgb_jpeg_lossy_gdcm.dcm, a red square that GDCM and pydicom 2.3
//    both decode as the YCbCr samples 76, 85, 255), and GDCM's decoder
//    hands back what the stream holds. The stream's word is libjpeg's rule
//    (jpegStreamIsYcbcr below); component ids 0, 1, 2 or R, G, B, or an Adobe
//    marker with transform 0, leave the samples RGB.
//  - Planar Configuration 1 (each frame all R, then all G, then all B) is
//    interleaved here for uncompressed data; decoders say what they give
//    back, and that is what is interleaved.
//  - RLE Lossless colour is decoded here (dicom_rle.h): GDCM 3.0's RLE
//    decoder puts the byte segments of 16- and 32-bit colour samples in the
//    wrong places (pydicom's SC_rgb_rle_16bit.dcm: red 65535 comes back as
//    green 65280 and blue 255).
//  - Refused, naming the file: Samples per Pixel other than 1 or 3, a colour
//    interpretation with one sample or a greyscale one with three, other
//    colour models (YBR_PARTIAL_*, YBR_RCT/ICT, ...), signed or 32-bit colour
//    samples (no Volume type holds them) and YBR samples other than 8 bits.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "medical_io/dicom/dicom_pixels.h"
#include "medical_io/dicom/dicom_prescan.h"

namespace voxflow {

enum class DicomColourModel { Rgb, YbrFull, YbrFull422 };

struct DicomColour {
  DicomColourModel model = DicomColourModel::Rgb;
  bool planar = false;      // Planar Configuration 1
  std::string photometric;  // Photometric Interpretation as the file says it
  bool operator==(const DicomColour&) const = default;
};

// The colour of an image from its header, or nullopt for greyscale. Throws
// std::runtime_error prefixed by `where` for the combinations refused above.
// `planarConfiguration` is 0 where the file has none.
std::optional<DicomColour> dicomColourOf(const std::string& where, int samplesPerPixel,
                                         const std::string& photometric, int planarConfiguration,
                                         const DicomPixelFormat& format);

// Samples one native (uncompressed) frame stores per pixel: 3, or 2 for
// YBR_FULL_422.
std::size_t storedSamplesPerPixel(const DicomColour& colour);

// One full-range YCbCr triplet as RGB (PS3.3 C.7.6.3.1.2), each 0..255.
void ybrFullToRgb(unsigned y, unsigned cb, unsigned cr, unsigned char rgb[3]);

// Whether a JPEG stream's three components are YCbCr, by libjpeg's rule: a
// JFIF marker, or an Adobe marker with transform 1, or neither marker and
// component ids 1, 2, 3. False for anything else, a stream without a frame
// header or one of other than 3 components.
bool jpegStreamIsYcbcr(const unsigned char* bytes, std::size_t length);

// One frame of `pixels` pixels as stored (`colour`'s layout, `bytesPerSample`
// 1 or 2 bytes a sample) into `out`: interleaved r, g, b (3 * pixels
// samples). `columns` is the row length (YBR_FULL_422 pairs pixels of a
// row).
void colourFrameToRgb(const char* stored, std::size_t pixels, int columns, int bytesPerSample,
                      const DicomColour& colour, char* out);

// All `frames` frames of a colour file as interleaved RGB samples (as
// stored, bitsAllocated/8 bytes each, in the machine's byte order): native
// pixels from the file where the pre-scan found them (dicom_native.h), RLE
// decoded by dicom_rle.h, anything else by GDCM (dicom_decode.h). Throws
// naming the file when the pixel data is shorter than the header says.
std::vector<char> colourDicomFrames(const std::filesystem::path& file, const std::optional<io::DicomPixelDataSpan>& span,
                                    const DicomPixelFormat& format, const DicomColour& colour, int columns, int rows,
                                    std::size_t frames);

}  // namespace voxflow
