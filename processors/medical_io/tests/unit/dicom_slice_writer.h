#pragma once
// Writes plain (classic) DICOM images of any integer pixel format in any
// transfer syntax for the tests, through GDCM's gdcm::Writer, as the
// multi-frame writer does (dicom_multiframe_writer.h): greyscale, one or
// several frames at one position, the stored words given as they are (bits
// above Bits Stored included, as scanners leave overlays there).
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "medical_io/tests/unit/dicom_multiframe_writer.h"

namespace voxflow::test {

struct TestImage {
  int columns = 4, rows = 3, frames = 1;
  int bitsAllocated = 16, bitsStored = 16;
  bool isSigned = false;
  bool wordsFor8Bit = false;  // 8-bit pixels in an OW (not OB) value
  double slope = 1.0, intercept = 0.0;
  glm::dvec3 position{0.0};
  std::string seriesUid = "1.2.826.0.1.3680043.2.1143.98.3";
  std::vector<std::uint32_t> words;  // columns x rows x frames; the low bitsAllocated bits of each are written
  gdcm::TransferSyntax::TSType syntax = gdcm::TransferSyntax::ExplicitVRLittleEndian;
};

// Writes `m` to `path`; false if GDCM fails.
inline bool writeImage(const TestImage& m, const std::filesystem::path& path, int instance = 1) {
  gdcm::Writer w;
  gdcm::File& file = w.GetFile();
  gdcm::DataSet& d = file.GetDataSet();
  putText(d, 0x0008, 0x0016, gdcm::VR::UI, "1.2.840.10008.5.1.4.1.1.7");  // Secondary Capture
  putText(d, 0x0008, 0x0018, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1143.98.1." + std::to_string(instance));
  putText(d, 0x0008, 0x0060, gdcm::VR::CS, "OT");
  putText(d, 0x0020, 0x000D, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1143.98.2");
  putText(d, 0x0020, 0x000E, gdcm::VR::UI, m.seriesUid);
  putText(d, 0x0020, 0x0011, gdcm::VR::IS, "3");
  putText(d, 0x0020, 0x0013, gdcm::VR::IS, std::to_string(instance));
  putText(d, 0x0020, 0x0032, gdcm::VR::DS, ds3(m.position));
  putText(d, 0x0020, 0x0037, gdcm::VR::DS, "1\\0\\0\\0\\1\\0");
  putUS(d, 0x0028, 0x0002, 1);
  putText(d, 0x0028, 0x0004, gdcm::VR::CS, "MONOCHROME2");
  if (m.frames > 1) putText(d, 0x0028, 0x0008, gdcm::VR::IS, std::to_string(m.frames));
  putUS(d, 0x0028, 0x0010, static_cast<std::uint16_t>(m.rows));
  putUS(d, 0x0028, 0x0011, static_cast<std::uint16_t>(m.columns));
  putText(d, 0x0028, 0x0030, gdcm::VR::DS, "0.5\\0.5");
  putUS(d, 0x0028, 0x0100, static_cast<std::uint16_t>(m.bitsAllocated));
  putUS(d, 0x0028, 0x0101, static_cast<std::uint16_t>(m.bitsStored));
  putUS(d, 0x0028, 0x0102, static_cast<std::uint16_t>(m.bitsStored - 1));
  putUS(d, 0x0028, 0x0103, m.isSigned ? 1 : 0);
  putText(d, 0x0028, 0x1052, gdcm::VR::DS, ds(m.intercept));
  putText(d, 0x0028, 0x1053, gdcm::VR::DS, ds(m.slope));
  // The pixel cells in this machine's (little endian) order: GDCM's writer
  // puts them in the file's.
  const std::size_t cell = static_cast<std::size_t>(m.bitsAllocated / 8);
  std::vector<char> bytes(m.words.size() * cell);
  for (std::size_t i = 0; i < m.words.size(); ++i) std::memcpy(bytes.data() + i * cell, &m.words[i], cell);
  if (bytes.size() % 2) bytes.push_back(0);  // values have even lengths
  gdcm::DataElement pixelData(gdcm::Tag(0x7FE0, 0x0010));
  pixelData.SetVR(m.bitsAllocated == 8 && !m.wordsFor8Bit ? gdcm::VR::OB : gdcm::VR::OW);
  pixelData.SetByteValue(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  if (m.syntax == gdcm::TransferSyntax::RLELossless) {
    gdcm::SmartPointer<gdcm::Image> image = new gdcm::Image;
    image->SetNumberOfDimensions(m.frames > 1 ? 3 : 2);
    image->SetDimension(0, static_cast<unsigned>(m.columns));
    image->SetDimension(1, static_cast<unsigned>(m.rows));
    if (m.frames > 1) image->SetDimension(2, static_cast<unsigned>(m.frames));
    image->SetPixelFormat(gdcm::PixelFormat(1, static_cast<unsigned short>(m.bitsAllocated),
                                            static_cast<unsigned short>(m.bitsStored),
                                            static_cast<unsigned short>(m.bitsStored - 1), m.isSigned ? 1 : 0));
    image->SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    image->SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    image->SetDataElement(pixelData);
    gdcm::ImageChangeTransferSyntax change;
    change.SetTransferSyntax(gdcm::TransferSyntax::RLELossless);
    change.SetInput(*image);
    if (!change.Change()) return false;
    d.Replace(change.GetOutput().GetDataElement());
  } else {
    d.Replace(pixelData);
  }
  file.GetHeader().SetDataSetTransferSyntax(m.syntax);
  w.SetFileName(path.string().c_str());
  return w.Write();
}

}  // namespace voxflow::test
