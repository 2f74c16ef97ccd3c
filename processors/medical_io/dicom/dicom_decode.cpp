#include "medical_io/dicom/dicom_decode.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

// GCC 12 takes a copy of an empty value in GDCM's fragment reader
// (gdcm::Fragment::ReadBacktrack, inlined here) for a null argument
// (-Wnonnull): GDCM's code, not a null of this file's.
#pragma GCC diagnostic ignored "-Wnonnull"
#include <gdcmImage.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfFragments.h>
#include <gdcmSwapper.h>

#include "medical_io/dicom/dicom_gdcm.h"
#include "medical_io/dicom/dicom_rle.h"
#include "voxflow/io/size_limits.h"

namespace voxflow {
namespace {

const gdcm::Tag kPixelData(0x7fe0, 0x0010), kBitsAllocated(0x0028, 0x0100);

// A US element's value, read from its bytes (not gdcm::Attribute, which
// asserts on an unexpected VR); `fallback` when absent or not 2 bytes.
unsigned shortValue(const gdcm::DataSet& ds, const gdcm::Tag& t, unsigned fallback) {
  if (!ds.FindDataElement(t)) return fallback;
  const gdcm::ByteValue* bv = ds.GetDataElement(t).GetByteValue();
  if (!bv || bv->GetLength() != 2 || !bv->GetPointer()) return fallback;
  std::uint16_t v;
  std::memcpy(&v, bv->GetPointer(), 2);
  return v;
}

// RLE Lossless (PS3.5 G): one fragment per frame, each a 64-byte header (the
// number of segments, one per byte of a pixel, and their 15 offsets) and the
// segments. GDCM's RLE decoder trusts that header and reads past its input
// when it lies (fuzz/corpus/dicom/regression-rle-segments.dcm: 65538
// segments), so it is checked here first.
void checkRle(const std::filesystem::path& file, const gdcm::DataElement& pixelData, const DicomPixelFormat& format,
              std::size_t frames, int samples = 1) {
  const gdcm::SequenceOfFragments* fragments = pixelData.GetSequenceOfFragments();
  if (!fragments) throw std::runtime_error(file.string() + ": RLE pixel data that is not encapsulated");
  if (fragments->GetNumberOfFragments() != frames) {
    throw std::runtime_error(file.string() + ": RLE pixel data in " + std::to_string(fragments->GetNumberOfFragments()) +
                             " fragments for " + std::to_string(frames) + " frames");
  }
  const std::uint32_t segments = static_cast<std::uint32_t>(samples * format.bitsAllocated / 8);
  for (std::size_t f = 0; f < frames; ++f) {
    const gdcm::ByteValue* bv = fragments->GetFragment(static_cast<unsigned>(f)).GetByteValue();
    const std::string where = file.string() + ": RLE fragment " + std::to_string(f + 1);
    if (!bv || !bv->GetPointer() || bv->GetLength() < 64) throw std::runtime_error(where + " has no 64-byte header");
    std::uint32_t header[16];
    std::memcpy(header, bv->GetPointer(), sizeof header);
    if (header[0] != segments)
      throw std::runtime_error(where + " has " + std::to_string(header[0]) + " segments, not " + std::to_string(segments));
    std::uint32_t previous = 63;
    for (std::uint32_t k = 1; k <= segments; ++k) {
      if (header[k] <= previous || header[k] >= bv->GetLength() || (k == 1 && header[k] != 64))
        throw std::runtime_error(where + ": segment " + std::to_string(k) + " starts outside the fragment");
      previous = header[k];
    }
  }
}

// The bytes of `file` from `offset` on, as a stream for GDCM (from memory:
// GDCM seeks before most reads, see dicom_reader.cpp), read at once.
std::unique_ptr<std::istringstream> bytesFrom(const std::filesystem::path& file, std::uint64_t offset) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the file");
  const std::uint64_t size = static_cast<std::uint64_t>(std::max<std::streamoff>(in.tellg(), 0));
  std::string all(static_cast<std::size_t>(size > offset ? size - offset : 0), '\0');
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(all.data(), static_cast<std::streamsize>(all.size()));
  all.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return std::make_unique<std::istringstream>(std::move(all));
}

// The encapsulated Pixel Data whose value starts at `span.offset`, read by
// GDCM's own fragment reader from those bytes alone (the pre-scan walked
// the items before, so their lengths add up).
gdcm::DataElement fragmentsAt(const std::filesystem::path& file, const io::DicomPixelDataSpan& span) {
  const std::unique_ptr<std::istringstream> bytes = bytesFrom(file, span.offset);
  gdcm::SmartPointer<gdcm::SequenceOfFragments> fragments = new gdcm::SequenceOfFragments;
  try {
    fragments->Read<gdcm::SwapperNoOp>(*bytes);  // encapsulated data is always little endian
  } catch (...) {  // GDCM throws what it likes, strings included
    throw std::runtime_error(file.string() + ": GDCM cannot read the fragments of its pixel data");
  }
  gdcm::DataElement pixelData(kPixelData);
  pixelData.SetVR(gdcm::VR::OB);
  pixelData.SetValue(*fragments);
  return pixelData;
}

// RLE colour frames, one fragment each, decoded by dicom_rle.h into
// interleaved samples.
std::vector<char> decodeRleColour(const std::filesystem::path& file, const gdcm::DataElement& pixelData,
                                  const DicomPixelFormat& format, int columns, int rows, std::size_t frames) {
  const gdcm::SequenceOfFragments* fragments = pixelData.GetSequenceOfFragments();
  if (!fragments) throw std::runtime_error(file.string() + ": RLE pixel data that is not encapsulated");
  if (fragments->GetNumberOfFragments() != frames) {
    throw std::runtime_error(file.string() + ": RLE pixel data in " + std::to_string(fragments->GetNumberOfFragments()) +
                             " fragments for " + std::to_string(frames) + " frames");
  }
  const int bytes = format.bitsAllocated / 8;
  const std::size_t pixels = static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
  const std::size_t frameBytes = pixels * 3 * static_cast<std::size_t>(bytes);
  io::checkAllocation(file, static_cast<std::uint64_t>(frameBytes) * frames, "the decoded pixels");
  std::vector<char> out(frameBytes * frames);
  for (std::size_t f = 0; f < frames; ++f) {
    const gdcm::ByteValue* bv = fragments->GetFragment(static_cast<unsigned>(f)).GetByteValue();
    decodeRleFrame(bv ? bv->GetPointer() : nullptr, bv ? static_cast<std::size_t>(bv->GetLength()) : std::size_t{0}, pixels, 3, bytes,
                   out.data() + f * frameBytes, file.string() + ": RLE fragment " + std::to_string(f + 1));
  }
  return out;
}

// Both decoders: greyscale where `colour` is null, else 3 samples a pixel
// whose decoded layout goes to `decoded`.
std::vector<char> decode(const std::filesystem::path& file, const DicomPixelFormat& format, int columns, int rows,
                         std::size_t frames, const std::optional<io::DicomPixelDataSpan>& span,
                         const DicomColour* colour, DicomColour* decoded) {
  const std::uint64_t samples = colour ? 3 : 1;
  const auto want = io::checkedProduct({static_cast<std::uint64_t>(columns), static_cast<std::uint64_t>(rows), frames,
                                        static_cast<std::uint64_t>(format.bitsAllocated / 8), samples});
  // What native pixel data must hold: YBR_FULL_422 stores two samples a pixel.
  const auto wantStored = colour ? io::checkedProduct({static_cast<std::uint64_t>(columns),
                                                       static_cast<std::uint64_t>(rows), frames,
                                                       static_cast<std::uint64_t>(format.bitsAllocated / 8),
                                                       storedSamplesPerPixel(*colour)})
                                 : want;
  if (!want || !wantStored) throw std::runtime_error(file.string() + ": the pixels' size overflows");
  io::prepareGdcm();
  gdcm::DataElement pixelData;
  gdcm::TransferSyntax ts;
  const gdcm::TransferSyntax spanTs(span ? gdcm::TransferSyntax::GetTSType(span->transferSyntax.c_str())
                                         : gdcm::TransferSyntax::TS_END);
  if (span && span->encapsulated && spanTs.IsValid() && spanTs.IsEncapsulated()) {
    pixelData = fragmentsAt(file, *span);
    ts = spanTs;
  } else {
    gdcm::Reader reader;
    {
      const std::unique_ptr<std::istringstream> bytes = bytesFrom(file, 0);
      reader.SetStream(*bytes);
      if (!reader.Read()) throw std::runtime_error(file.string() + ": GDCM cannot read the file");
    }  // GDCM keeps what it read
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    if (!ds.FindDataElement(kPixelData) || ds.GetDataElement(kPixelData).IsEmpty())
      throw std::runtime_error(file.string() + ": has no pixel data");
    if (shortValue(ds, kBitsAllocated, 0) != static_cast<unsigned>(format.bitsAllocated))
      throw std::runtime_error(file.string() + ": its pixel format (Bits Allocated) is not the series'");
    pixelData = ds.GetDataElement(kPixelData);
    ts = reader.GetFile().GetHeader().GetDataSetTransferSyntax();
  }
  gdcm::Image image;
  image.SetNumberOfDimensions(frames > 1 ? 3 : 2);
  image.SetDimension(0, static_cast<unsigned>(columns));
  image.SetDimension(1, static_cast<unsigned>(rows));
  if (frames > 1) image.SetDimension(2, static_cast<unsigned>(frames));
  // High Bit as nearly every image has it: GDCM asserts when it is not below
  // Bits Stored (fuzz/corpus/dicom/regression-high-bit.dcm). GDCM clears
  // the bits above Bits Stored of 16-bit pixels only, and asserts (aborts)
  // on 8- and 32-bit ones with fewer bits stored than allocated: those are
  // given to it as whole cells, the rescale masks and sign-extends them
  // (dicom_pixels.h) as it does any decoded pixels.
  const int bitsStored = format.bitsAllocated == 16 ? format.bitsStored : format.bitsAllocated;
  const unsigned highBit = static_cast<unsigned>(bitsStored - 1);
  image.SetPixelFormat(gdcm::PixelFormat(static_cast<unsigned short>(samples),
                                         static_cast<unsigned short>(format.bitsAllocated),
                                         static_cast<unsigned short>(bitsStored),
                                         static_cast<unsigned short>(highBit), format.isSigned ? 1 : 0));
  if (colour) {
    if (ts == gdcm::TransferSyntax::RLELossless) {
      checkRle(file, pixelData, format, frames, 3);
      *decoded = DicomColour{colour->model, false, colour->photometric};
      return decodeRleColour(file, pixelData, format, columns, rows, frames);
    }
    image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::GetPIType(colour->photometric.c_str()));
    image.SetPlanarConfiguration(colour->planar ? 1 : 0);
  } else {
    image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
  }
  if (ts == gdcm::TransferSyntax::RLELossless) checkRle(file, pixelData, format, frames);
  image.SetTransferSyntax(ts);
  image.SetDataElement(pixelData);
  // Native pixel data shorter than the header says is refused before GDCM
  // copies it (it would read past the value).
  const gdcm::ByteValue* native = pixelData.GetByteValue();
  const std::uint64_t have = native ? static_cast<std::uint64_t>(native->GetLength()) : image.GetBufferLength();
  if (have < (native ? *wantStored : *want) || image.GetBufferLength() < *want) {
    throw std::runtime_error(file.string() + ": holds " + std::to_string(have) + " bytes of pixels, its header says " +
                             std::to_string(native ? *wantStored : *want) +
                             (frames > 1 ? " (" + std::to_string(frames) + " frames)" : ""));
  }
  io::checkAllocation(file, image.GetBufferLength(), "the decoded pixels");
  std::vector<char> pixels(image.GetBufferLength());
  if (!image.GetBuffer(pixels.data())) throw std::runtime_error(file.string() + ": cannot decode its pixel data");
  if (colour) {
    // The decoders report what they hand back: GDCM's JPEG codec keeps
    // YCbCr as stored but upsampled and interleaved, its native path
    // expands YBR_FULL_422 too (tested in test_dicom_colour.cpp).
    const std::string pi = gdcm::PhotometricInterpretation::GetPIString(image.GetPhotometricInterpretation());
    std::string trimmed = pi;
    while (!trimmed.empty() && (trimmed.back() == ' ' || trimmed.back() == '\0')) trimmed.pop_back();
    if (trimmed == "RGB") *decoded = DicomColour{DicomColourModel::Rgb, false, trimmed};
    else if (trimmed == "YBR_FULL" || trimmed == "YBR_FULL_422") *decoded = DicomColour{DicomColourModel::YbrFull, false, trimmed};
    else throw std::runtime_error(file.string() + ": GDCM decodes its " + colour->photometric + " pixels as " + trimmed +
                                  ", which Voxflow does not convert to RGB");
    decoded->planar = image.GetPlanarConfiguration() == 1;
    // Lossy JPEG labelled RGB whose stream says YCbCr (dicom_colour.h):
    // GDCM hands back the YCbCr samples.
    const gdcm::SequenceOfFragments* fragments = pixelData.GetSequenceOfFragments();
    if (decoded->model == DicomColourModel::Rgb && fragments && fragments->GetNumberOfFragments() > 0 &&
        (ts == gdcm::TransferSyntax::JPEGBaselineProcess1 || ts == gdcm::TransferSyntax::JPEGExtendedProcess2_4)) {
      const gdcm::ByteValue* first = fragments->GetFragment(0).GetByteValue();
      if (first && first->GetPointer() &&
          jpegStreamIsYcbcr(reinterpret_cast<const unsigned char*>(first->GetPointer()), first->GetLength()))
        decoded->model = DicomColourModel::YbrFull;
    }
  }
  return pixels;
}

}  // namespace

std::vector<char> decodeDicomPixels(const std::filesystem::path& file, const DicomPixelFormat& format, int columns,
                                    int rows, std::size_t frames, const std::optional<io::DicomPixelDataSpan>& span) {
  return decode(file, format, columns, rows, frames, span, nullptr, nullptr);
}

std::vector<char> decodeDicomColourPixels(const std::filesystem::path& file, const DicomPixelFormat& format,
                                          const DicomColour& colour, int columns, int rows, std::size_t frames,
                                          const std::optional<io::DicomPixelDataSpan>& span, DicomColour& decoded) {
  return decode(file, format, columns, rows, frames, span, &colour, &decoded);
}

}  // namespace voxflow
