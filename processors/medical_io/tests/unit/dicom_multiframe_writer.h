#pragma once
// Writes multi-frame DICOM files with known geometry and values for the
// tests, through GDCM's plain gdcm::Writer (gdcm::ImageWriter would rewrite
// the functional groups from its own idea of the geometry): every element
// is put in by hand, as a scanner would write it.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gdcmDataSet.h>
#include <gdcmFile.h>
#include <gdcmImage.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmWriter.h>
#include <glm/glm.hpp>

namespace voxflow::test {

inline void putText(gdcm::DataSet& ds, std::uint16_t g, std::uint16_t e, gdcm::VR::VRType vr, std::string v) {
  if (v.size() % 2) v += vr == gdcm::VR::UI ? '\0' : ' ';
  gdcm::DataElement de(gdcm::Tag(g, e));
  de.SetVR(vr);
  de.SetByteValue(v.data(), static_cast<std::uint32_t>(v.size()));
  ds.Replace(de);
}

template <typename T>
void putBinary(gdcm::DataSet& ds, std::uint16_t g, std::uint16_t e, gdcm::VR::VRType vr, const std::vector<T>& v) {
  gdcm::DataElement de(gdcm::Tag(g, e));
  de.SetVR(vr);
  de.SetByteValue(reinterpret_cast<const char*>(v.data()), static_cast<std::uint32_t>(v.size() * sizeof(T)));
  ds.Replace(de);
}

inline void putUS(gdcm::DataSet& ds, std::uint16_t g, std::uint16_t e, std::uint16_t v) {
  putBinary<std::uint16_t>(ds, g, e, gdcm::VR::US, {v});
}

inline std::string ds(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.6g", v);
  return s;
}

inline std::string ds3(glm::dvec3 v) { return ds(v.x) + "\\" + ds(v.y) + "\\" + ds(v.z); }

// A sequence of one item per data set, undefined lengths.
inline void putSequence(gdcm::DataSet& ds, std::uint16_t g, std::uint16_t e, const std::vector<gdcm::DataSet>& items) {
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq = new gdcm::SequenceOfItems;
  sq->SetLengthToUndefined();
  for (const auto& nested : items) {
    gdcm::Item item;
    item.SetVLToUndefined();
    item.SetNestedDataSet(nested);
    sq->AddItem(item);
  }
  gdcm::DataElement de(gdcm::Tag(g, e));
  de.SetVR(gdcm::VR::SQ);
  de.SetValue(*sq);
  de.SetVLToUndefined();
  ds.Replace(de);
}

inline gdcm::DataSet oneElement(std::uint16_t g, std::uint16_t e, gdcm::VR::VRType vr, const std::string& v) {
  gdcm::DataSet d;
  putText(d, g, e, vr, v);
  return d;
}

// Puts native pixel data into `file`, or, with `rle`, the same frames
// compressed by GDCM's own RLE codec (the encapsulated pixel data replaces
// the native one), and sets the data set's transfer syntax to match.
inline bool putPixels(gdcm::File& file, const gdcm::DataElement& pixelData, glm::ivec3 dims,
                      const gdcm::PixelFormat& format, bool rle) {
  gdcm::DataSet& d = file.GetDataSet();
  if (!rle) {
    d.Replace(pixelData);
    file.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    return true;
  }
  // The filter keeps a reference-counted pointer to its input: a heap image.
  gdcm::SmartPointer<gdcm::Image> image = new gdcm::Image;
  image->SetNumberOfDimensions(3);
  for (unsigned i = 0; i < 3; ++i) image->SetDimension(i, static_cast<unsigned>(dims[static_cast<int>(i)]));
  image->SetPixelFormat(format);
  image->SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
  image->SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  image->SetDataElement(pixelData);
  gdcm::ImageChangeTransferSyntax change;
  change.SetTransferSyntax(gdcm::TransferSyntax::RLELossless);
  change.SetInput(*image);
  if (!change.Change()) return false;
  d.Replace(change.GetOutput().GetDataElement());
  file.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::RLELossless);
  return true;
}

struct TestFrame {
  glm::dvec3 position{0.0};
  std::optional<int> temporalIndex;     // Frame Content: Temporal Position Index
  std::optional<std::uint32_t> dimensionTime;  // Dimension Index Values' second value (a temporal dimension)
  std::optional<double> triggerDelayMs; // Cardiac Synchronization
  std::vector<std::int16_t> pixels;     // columns x rows, row by row
};

struct TestMultiFrame {
  int columns = 4, rows = 3;
  glm::dvec3 rowDirection{1, 0, 0}, columnDirection{0, 1, 0};
  glm::dvec2 pixelSpacing{0.5, 0.75};  // (x, y): written as Pixel Spacing "y\x"
  double slope = 1.0, intercept = 0.0;
  bool enhanced = true;            // functional groups; else classic with one position
  bool perFrameRescale = false;    // the Pixel Value Transformation per frame, slope + frame index
  std::optional<double> frameTimeMs;               // classic: Frame Time
  std::vector<double> frameTimeVectorMs;           // classic: Frame Time Vector
  std::vector<TestFrame> frames;
  bool rle = false;  // the pixel data RLE Lossless compressed (encapsulated), not native
};

// Writes `m` to `path` (explicit VR little endian); false if GDCM fails.
inline bool writeMultiFrame(const TestMultiFrame& m, const std::filesystem::path& path) {
  gdcm::Writer w;
  gdcm::File& file = w.GetFile();
  gdcm::DataSet& d = file.GetDataSet();
  const std::string sopClass = m.enhanced ? "1.2.840.10008.5.1.4.1.1.4.1"  // Enhanced MR Image Storage
                                          : "1.2.840.10008.5.1.4.1.1.7.3";  // Multi-frame Grayscale Word SC
  putText(d, 0x0008, 0x0016, gdcm::VR::UI, sopClass);
  putText(d, 0x0008, 0x0018, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1143.99.1");
  putText(d, 0x0008, 0x0060, gdcm::VR::CS, "MR");
  putText(d, 0x0020, 0x000D, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1143.99.2");
  putText(d, 0x0020, 0x000E, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1143.99.3");
  putText(d, 0x0020, 0x0011, gdcm::VR::IS, "7");
  putText(d, 0x0008, 0x103E, gdcm::VR::LO, "multi-frame test");
  putUS(d, 0x0028, 0x0002, 1);
  putText(d, 0x0028, 0x0004, gdcm::VR::CS, "MONOCHROME2");
  putText(d, 0x0028, 0x0008, gdcm::VR::IS, std::to_string(m.frames.size()));
  putUS(d, 0x0028, 0x0010, static_cast<std::uint16_t>(m.rows));
  putUS(d, 0x0028, 0x0011, static_cast<std::uint16_t>(m.columns));
  putUS(d, 0x0028, 0x0100, 16);
  putUS(d, 0x0028, 0x0101, 12);  // 12 of 16 bits: rescaled by 2 the range still fits int16
  putUS(d, 0x0028, 0x0102, 11);
  putUS(d, 0x0028, 0x0103, 1);
  const std::string orientation = ds3(m.rowDirection) + "\\" + ds3(m.columnDirection);
  const std::string spacing = ds(m.pixelSpacing.y) + "\\" + ds(m.pixelSpacing.x);
  if (m.enhanced) {
    gdcm::DataSet shared;
    gdcm::DataSet measures;
    putText(measures, 0x0028, 0x0030, gdcm::VR::DS, spacing);
    putText(measures, 0x0018, 0x0050, gdcm::VR::DS, "2");
    putSequence(shared, 0x0028, 0x9110, {measures});
    putSequence(shared, 0x0020, 0x9116, {oneElement(0x0020, 0x0037, gdcm::VR::DS, orientation)});
    if (!m.perFrameRescale) {
      gdcm::DataSet rescale;
      putText(rescale, 0x0028, 0x1052, gdcm::VR::DS, ds(m.intercept));
      putText(rescale, 0x0028, 0x1053, gdcm::VR::DS, ds(m.slope));
      putText(rescale, 0x0028, 0x1054, gdcm::VR::LO, "US");
      putSequence(shared, 0x0028, 0x9145, {rescale});
    }
    std::vector<gdcm::DataSet> perFrame;
    bool dimensions = false;
    for (std::size_t i = 0; i < m.frames.size(); ++i) {
      const TestFrame& f = m.frames[i];
      gdcm::DataSet item;
      putSequence(item, 0x0020, 0x9113, {oneElement(0x0020, 0x0032, gdcm::VR::DS, ds3(f.position))});
      gdcm::DataSet content;
      if (f.temporalIndex) putBinary<std::uint32_t>(content, 0x0020, 0x9128, gdcm::VR::UL, {static_cast<std::uint32_t>(*f.temporalIndex)});
      if (f.dimensionTime) {
        putBinary<std::uint32_t>(content, 0x0020, 0x9157, gdcm::VR::UL, {static_cast<std::uint32_t>(i + 1), *f.dimensionTime});
        dimensions = true;
      }
      putSequence(item, 0x0020, 0x9111, {content});
      if (f.triggerDelayMs) {
        gdcm::DataSet cardiac;
        putBinary<double>(cardiac, 0x0020, 0x9153, gdcm::VR::FD, {*f.triggerDelayMs});
        putSequence(item, 0x0018, 0x9118, {cardiac});
      }
      if (m.perFrameRescale) {
        gdcm::DataSet rescale;
        putText(rescale, 0x0028, 0x1052, gdcm::VR::DS, ds(m.intercept));
        putText(rescale, 0x0028, 0x1053, gdcm::VR::DS, ds(m.slope + static_cast<double>(i)));
        putSequence(item, 0x0028, 0x9145, {rescale});
      }
      perFrame.push_back(item);
    }
    if (dimensions) {
      // Two dimensions: a stack position (In-Stack Position Number, which the
      // frames number 1..n here) and the cardiac trigger delay.
      auto dimension = [](std::uint16_t g, std::uint16_t e) {
        gdcm::DataSet item;
        const std::uint16_t at[2] = {g, e};
        const std::uint16_t fg[2] = {0x0020, 0x9111};
        putBinary<std::uint16_t>(item, 0x0020, 0x9165, gdcm::VR::AT, {at[0], at[1]});
        putBinary<std::uint16_t>(item, 0x0020, 0x9167, gdcm::VR::AT, {fg[0], fg[1]});
        return item;
      };
      putSequence(d, 0x0020, 0x9222, {dimension(0x0020, 0x9057), dimension(0x0020, 0x9153)});
    }
    putSequence(d, 0x5200, 0x9229, {shared});
    putSequence(d, 0x5200, 0x9230, perFrame);
  } else {
    putText(d, 0x0020, 0x0032, gdcm::VR::DS, ds3(m.frames.front().position));
    putText(d, 0x0020, 0x0037, gdcm::VR::DS, orientation);
    putText(d, 0x0028, 0x0030, gdcm::VR::DS, spacing);
    putText(d, 0x0028, 0x1052, gdcm::VR::DS, ds(m.intercept));
    putText(d, 0x0028, 0x1053, gdcm::VR::DS, ds(m.slope));
    if (m.frameTimeMs) putText(d, 0x0018, 0x1063, gdcm::VR::DS, ds(*m.frameTimeMs));
    if (!m.frameTimeVectorMs.empty()) {
      std::string v;
      for (double t : m.frameTimeVectorMs) v += (v.empty() ? "" : "\\") + ds(t);
      putText(d, 0x0018, 0x1065, gdcm::VR::DS, v);
    }
  }
  std::vector<std::int16_t> pixels;
  for (const auto& f : m.frames) pixels.insert(pixels.end(), f.pixels.begin(), f.pixels.end());
  gdcm::DataElement pixelData(gdcm::Tag(0x7FE0, 0x0010));
  pixelData.SetVR(gdcm::VR::OW);
  pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()), static_cast<std::uint32_t>(pixels.size() * 2));
  if (!putPixels(file, pixelData, {m.columns, m.rows, static_cast<int>(m.frames.size())},
                 gdcm::PixelFormat(1, 16, 12, 11, 1), m.rle))
    return false;
  w.SetFileName(path.string().c_str());
  return w.Write();
}

}  // namespace voxflow::test
