#pragma once
// Writes DICOM Segmentation (SEG) files for the tests through GDCM's
// gdcm::Writer, element by element as dcmqi or highdicom lay them out: the
// Segment Sequence (number, label, CIELab colour, property type code),
// shared functional groups (pixel measures, orientation) and per-frame ones
// (plane position, segment identification), binary frames packed 8 pixels a
// byte (lowest bit first, frames back to back) or fractional ones a byte
// each.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "medical_io/tests/unit/dicom_multiframe_writer.h"

namespace voxflow::test {

struct TestSegment {
  unsigned number = 1;
  std::string label;
  std::optional<std::array<std::uint16_t, 3>> cielab;
  std::string codeValue, codingScheme, codeMeaning;  // the property type; none when codeValue is empty
};

struct TestSegFrame {
  unsigned segment = 1;
  glm::dvec3 position{0.0};
  std::optional<std::string> orientation;  // a frame's own Plane Orientation, where given
  std::vector<std::uint8_t> pixels;        // columns x rows: 0/1 (binary) or the fractional value
};

struct TestSeg {
  int columns = 4, rows = 3;
  bool fractional = false;
  unsigned maxFractional = 255;
  std::string orientation = "1\\0\\0\\0\\1\\0";
  std::string pixelSpacing = "0.75\\0.5";  // between rows \ between columns (y \ x)
  std::optional<std::string> spacingBetweenSlices;
  bool rle = false;  // fractional frames RLE Lossless compressed (GDCM's codec), not native
  std::vector<TestSegment> segments;
  std::vector<TestSegFrame> frames;
};

inline bool writeSeg(const TestSeg& m, const std::filesystem::path& path) {
  gdcm::Writer w;
  gdcm::File& file = w.GetFile();
  gdcm::DataSet& d = file.GetDataSet();
  putText(d, 0x0008, 0x0016, gdcm::VR::UI, "1.2.840.10008.5.1.4.1.1.66.4");  // Segmentation Storage
  putText(d, 0x0008, 0x0018, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1143.96.1");
  putText(d, 0x0008, 0x0060, gdcm::VR::CS, "SEG");
  putText(d, 0x0020, 0x000D, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1143.96.2");
  putText(d, 0x0020, 0x000E, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1143.96.3");
  putText(d, 0x0020, 0x0011, gdcm::VR::IS, "100");
  putUS(d, 0x0028, 0x0002, 1);
  putText(d, 0x0028, 0x0004, gdcm::VR::CS, "MONOCHROME2");
  putText(d, 0x0028, 0x0008, gdcm::VR::IS, std::to_string(m.frames.size()));
  putUS(d, 0x0028, 0x0010, static_cast<std::uint16_t>(m.rows));
  putUS(d, 0x0028, 0x0011, static_cast<std::uint16_t>(m.columns));
  const std::uint16_t bits = m.fractional ? 8 : 1;
  putUS(d, 0x0028, 0x0100, bits);
  putUS(d, 0x0028, 0x0101, bits);
  putUS(d, 0x0028, 0x0102, static_cast<std::uint16_t>(bits - 1));
  putUS(d, 0x0028, 0x0103, 0);
  putText(d, 0x0062, 0x0001, gdcm::VR::CS, m.fractional ? "FRACTIONAL" : "BINARY");
  if (m.fractional) {
    putText(d, 0x0062, 0x0010, gdcm::VR::CS, "PROBABILITY");
    putUS(d, 0x0062, 0x000E, static_cast<std::uint16_t>(m.maxFractional));
  }
  std::vector<gdcm::DataSet> segments;
  for (const TestSegment& s : m.segments) {
    gdcm::DataSet item;
    putUS(item, 0x0062, 0x0004, static_cast<std::uint16_t>(s.number));
    putText(item, 0x0062, 0x0005, gdcm::VR::LO, s.label);
    putText(item, 0x0062, 0x0008, gdcm::VR::CS, "MANUAL");
    if (s.cielab) putBinary<std::uint16_t>(item, 0x0062, 0x000D, gdcm::VR::US, {(*s.cielab)[0], (*s.cielab)[1], (*s.cielab)[2]});
    if (!s.codeValue.empty()) {
      gdcm::DataSet code;
      putText(code, 0x0008, 0x0100, gdcm::VR::SH, s.codeValue);
      putText(code, 0x0008, 0x0102, gdcm::VR::SH, s.codingScheme);
      putText(code, 0x0008, 0x0104, gdcm::VR::LO, s.codeMeaning);
      putSequence(item, 0x0062, 0x000F, {code});
    }
    segments.push_back(item);
  }
  putSequence(d, 0x0062, 0x0002, segments);
  gdcm::DataSet shared, measures;
  putText(measures, 0x0028, 0x0030, gdcm::VR::DS, m.pixelSpacing);
  putText(measures, 0x0018, 0x0050, gdcm::VR::DS, "1.5");
  if (m.spacingBetweenSlices) putText(measures, 0x0018, 0x0088, gdcm::VR::DS, *m.spacingBetweenSlices);
  putSequence(shared, 0x0028, 0x9110, {measures});
  putSequence(shared, 0x0020, 0x9116, {oneElement(0x0020, 0x0037, gdcm::VR::DS, m.orientation)});
  putSequence(d, 0x5200, 0x9229, {shared});
  std::vector<gdcm::DataSet> perFrame;
  for (const TestSegFrame& f : m.frames) {
    gdcm::DataSet item;
    putSequence(item, 0x0020, 0x9113, {oneElement(0x0020, 0x0032, gdcm::VR::DS, ds3(f.position))});
    if (f.orientation) putSequence(item, 0x0020, 0x9116, {oneElement(0x0020, 0x0037, gdcm::VR::DS, *f.orientation)});
    gdcm::DataSet id;
    putUS(id, 0x0062, 0x000B, static_cast<std::uint16_t>(f.segment));
    putSequence(item, 0x0062, 0x000A, {id});
    perFrame.push_back(item);
  }
  putSequence(d, 0x5200, 0x9230, perFrame);
  std::vector<char> bytes;
  if (m.fractional) {
    for (const auto& f : m.frames) bytes.insert(bytes.end(), f.pixels.begin(), f.pixels.end());
  } else {
    std::size_t bit = 0;
    for (const auto& f : m.frames)
      for (std::uint8_t v : f.pixels) {
        if (bit % 8 == 0) bytes.push_back(0);
        if (v) bytes.back() = static_cast<char>(bytes.back() | (1 << (bit % 8)));
        ++bit;
      }
  }
  if (bytes.size() % 2) bytes.push_back(0);
  gdcm::DataElement pixelData(gdcm::Tag(0x7FE0, 0x0010));
  pixelData.SetVR(gdcm::VR::OB);
  pixelData.SetByteValue(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  if (!putPixels(file, pixelData, {m.columns, m.rows, static_cast<int>(m.frames.size())},
                 gdcm::PixelFormat(1, 8, 8, 7, 0), m.rle && m.fractional))
    return false;
  w.SetFileName(path.string().c_str());
  return w.Write();
}

}  // namespace voxflow::test
