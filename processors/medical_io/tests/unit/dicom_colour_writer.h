#pragma once
// Writes colour DICOM images for the tests through GDCM's gdcm::Writer, as
// the greyscale writers do (dicom_multiframe_writer.h): RGB, YBR_FULL and
// YBR_FULL_422 samples given as they are to be stored, either planar
// configuration, native, RLE (encoded here, literal runs only, so the test
// does not depend on GDCM's RLE codec) or JPEG baseline (GDCM's encoder).
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <gdcmFragment.h>
#include <gdcmSequenceOfFragments.h>

#include "medical_io/tests/unit/dicom_multiframe_writer.h"

namespace voxflow::test {

struct TestColourImage {
  int columns = 4, rows = 2, frames = 1;
  int bitsAllocated = 8;
  int samplesPerPixel = 3;       // written as it is: the tests also write wrong ones
  std::string photometric = "RGB";
  int planar = 0;
  glm::dvec3 position{0.0};
  std::string seriesUid = "1.2.826.0.1.3680043.2.1143.97.3";
  // The stored samples of all frames in the file's order (for planar 1:
  // each frame's R plane, G plane, B plane), in this machine's byte order.
  std::vector<std::uint16_t> samples;
  gdcm::TransferSyntax::TSType syntax = gdcm::TransferSyntax::ExplicitVRLittleEndian;
};

// PackBits with literal runs only: a run of up to 128 bytes after the
// control byte (run length - 1).
inline std::vector<char> packBitsLiteral(const std::vector<unsigned char>& bytes) {
  std::vector<char> out;
  for (std::size_t i = 0; i < bytes.size(); i += 128) {
    const std::size_t n = std::min<std::size_t>(128, bytes.size() - i);
    out.push_back(static_cast<char>(n - 1));
    out.insert(out.end(), bytes.begin() + static_cast<std::ptrdiff_t>(i),
               bytes.begin() + static_cast<std::ptrdiff_t>(i + n));
  }
  if (out.size() % 2) out.push_back(static_cast<char>(-128));  // a no-op keeps segments even
  return out;
}

// One RLE frame of interleaved samples (PS3.5 G): one segment per byte of
// each sample, most significant first, sample after sample.
inline std::vector<char> rleFrame(const std::vector<std::uint16_t>& interleaved, int samples, int bytes) {
  const std::size_t pixels = interleaved.size() / static_cast<std::size_t>(samples);
  std::vector<std::vector<char>> segments;
  for (int s = 0; s < samples; ++s) {
    for (int b = bytes - 1; b >= 0; --b) {
      std::vector<unsigned char> plane(pixels);
      for (std::size_t i = 0; i < pixels; ++i)
        plane[i] = static_cast<unsigned char>(interleaved[i * static_cast<std::size_t>(samples) + static_cast<std::size_t>(s)] >> (8 * b));
      segments.push_back(packBitsLiteral(plane));
    }
  }
  std::uint32_t header[16] = {};
  header[0] = static_cast<std::uint32_t>(segments.size());
  std::uint32_t offset = 64;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    header[k + 1] = offset;
    offset += static_cast<std::uint32_t>(segments[k].size());
  }
  std::vector<char> out(64);
  std::memcpy(out.data(), header, 64);
  for (const auto& s : segments) out.insert(out.end(), s.begin(), s.end());
  return out;
}

// Writes `m` to `path`; false if GDCM fails.
inline bool writeColourImage(const TestColourImage& m, const std::filesystem::path& path, int instance = 1) {
  gdcm::Writer w;
  gdcm::File& file = w.GetFile();
  gdcm::DataSet& d = file.GetDataSet();
  putText(d, 0x0008, 0x0016, gdcm::VR::UI, m.frames > 1 ? "1.2.840.10008.5.1.4.1.1.7.4"  // Multi-frame True Color SC
                                                        : "1.2.840.10008.5.1.4.1.1.7");
  putText(d, 0x0008, 0x0018, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1143.97.1." + std::to_string(instance));
  putText(d, 0x0008, 0x0060, gdcm::VR::CS, "OT");
  putText(d, 0x0020, 0x000D, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1143.97.2");
  putText(d, 0x0020, 0x000E, gdcm::VR::UI, m.seriesUid);
  putText(d, 0x0020, 0x0011, gdcm::VR::IS, "5");
  putText(d, 0x0020, 0x0013, gdcm::VR::IS, std::to_string(instance));
  putText(d, 0x0020, 0x0032, gdcm::VR::DS, ds3(m.position));
  putText(d, 0x0020, 0x0037, gdcm::VR::DS, "1\\0\\0\\0\\1\\0");
  putUS(d, 0x0028, 0x0002, static_cast<std::uint16_t>(m.samplesPerPixel));
  putText(d, 0x0028, 0x0004, gdcm::VR::CS, m.photometric);
  if (m.samplesPerPixel > 1) putUS(d, 0x0028, 0x0006, static_cast<std::uint16_t>(m.planar));
  if (m.frames > 1) putText(d, 0x0028, 0x0008, gdcm::VR::IS, std::to_string(m.frames));
  putUS(d, 0x0028, 0x0010, static_cast<std::uint16_t>(m.rows));
  putUS(d, 0x0028, 0x0011, static_cast<std::uint16_t>(m.columns));
  putText(d, 0x0028, 0x0030, gdcm::VR::DS, "0.5\\0.5");
  putUS(d, 0x0028, 0x0100, static_cast<std::uint16_t>(m.bitsAllocated));
  putUS(d, 0x0028, 0x0101, static_cast<std::uint16_t>(m.bitsAllocated));
  putUS(d, 0x0028, 0x0102, static_cast<std::uint16_t>(m.bitsAllocated - 1));
  putUS(d, 0x0028, 0x0103, 0);
  const std::size_t cell = static_cast<std::size_t>(m.bitsAllocated / 8);
  std::vector<char> bytes(m.samples.size() * cell);
  for (std::size_t i = 0; i < m.samples.size(); ++i) std::memcpy(bytes.data() + i * cell, &m.samples[i], cell);
  if (bytes.size() % 2) bytes.push_back(0);
  gdcm::DataElement pixelData(gdcm::Tag(0x7FE0, 0x0010));
  pixelData.SetVR(m.bitsAllocated == 8 ? gdcm::VR::OB : gdcm::VR::OW);
  if (m.syntax == gdcm::TransferSyntax::RLELossless) {
    // Interleaved input (planar 0) is what the frames are encoded from.
    const std::size_t perFrame = m.samples.size() / static_cast<std::size_t>(m.frames);
    gdcm::SmartPointer<gdcm::SequenceOfFragments> fragments = new gdcm::SequenceOfFragments;
    for (int f = 0; f < m.frames; ++f) {
      const std::vector<std::uint16_t> frame(m.samples.begin() + static_cast<std::ptrdiff_t>(f * perFrame),
                                             m.samples.begin() + static_cast<std::ptrdiff_t>((f + 1) * perFrame));
      const std::vector<char> rle = rleFrame(frame, m.samplesPerPixel, m.bitsAllocated / 8);
      gdcm::Fragment fragment;
      fragment.SetByteValue(rle.data(), static_cast<std::uint32_t>(rle.size()));
      fragments->AddFragment(fragment);
    }
    pixelData.SetValue(*fragments);
    d.Replace(pixelData);
  } else if (m.syntax == gdcm::TransferSyntax::JPEGBaselineProcess1) {
    pixelData.SetByteValue(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
    gdcm::SmartPointer<gdcm::Image> image = new gdcm::Image;
    image->SetNumberOfDimensions(m.frames > 1 ? 3 : 2);
    image->SetDimension(0, static_cast<unsigned>(m.columns));
    image->SetDimension(1, static_cast<unsigned>(m.rows));
    if (m.frames > 1) image->SetDimension(2, static_cast<unsigned>(m.frames));
    image->SetPixelFormat(gdcm::PixelFormat(3, 8, 8, 7, 0));
    image->SetPhotometricInterpretation(gdcm::PhotometricInterpretation::GetPIType(m.photometric.c_str()));
    image->SetPlanarConfiguration(static_cast<unsigned>(m.planar));
    image->SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    image->SetDataElement(pixelData);
    gdcm::ImageChangeTransferSyntax change;
    change.SetTransferSyntax(gdcm::TransferSyntax::JPEGBaselineProcess1);
    change.SetInput(*image);
    if (!change.Change()) return false;
    d.Replace(change.GetOutput().GetDataElement());
    // What GDCM's encoder wrote the samples as.
    putText(d, 0x0028, 0x0004, gdcm::VR::CS,
            gdcm::PhotometricInterpretation::GetPIString(change.GetOutput().GetPhotometricInterpretation()));
    putUS(d, 0x0028, 0x0006, static_cast<std::uint16_t>(change.GetOutput().GetPlanarConfiguration()));
  } else {
    pixelData.SetByteValue(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
    d.Replace(pixelData);
  }
  file.GetHeader().SetDataSetTransferSyntax(m.syntax);
  w.SetFileName(path.string().c_str());
  return w.Write();
}

}  // namespace voxflow::test
