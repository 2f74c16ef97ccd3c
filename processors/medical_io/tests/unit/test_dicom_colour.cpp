// Colour DICOM (dicom_colour.h): RGB, YBR_FULL and YBR_FULL_422 files in
// each planar configuration, native, RLE and JPEG baseline, single- and
// multi-frame, written here (dicom_colour_writer.h) and read back through
// the registry as `voxflow info` reads them: 3 channels, every sample; the
// YBR conversion on known values; and the refusals of a wrong sample count
// and of pixel data too short for three samples.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "medical_io/dicom/dicom_colour.h"
#include "medical_io/dicom/dicom_rle.h"
#include "medical_io/tests/unit/dicom_colour_writer.h"
#include "medical_io/tests/unit/read_with_module.h"
#include "temp_dir_test.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;
using test::TestColourImage;

// The RGB of pixel (i, j) of frame f: every sample different.
std::array<std::uint16_t, 3> rgbOf(int i, int j, int f) {
  return {static_cast<std::uint16_t>(10 + 40 * i + f), static_cast<std::uint16_t>(200 - 30 * j - f),
          static_cast<std::uint16_t>(60 + 20 * i + 25 * j + 3 * f)};
}

// The stored samples of `m`'s frames from rgbOf, in `m.planar`'s layout.
void fillRgb(TestColourImage& m, int scale = 1) {
  m.samples.clear();
  for (int f = 0; f < m.frames; ++f) {
    if (m.planar == 0) {
      for (int j = 0; j < m.rows; ++j)
        for (int i = 0; i < m.columns; ++i)
          for (std::uint16_t s : rgbOf(i, j, f)) m.samples.push_back(static_cast<std::uint16_t>(s * scale));
    } else {
      for (int c = 0; c < 3; ++c)
        for (int j = 0; j < m.rows; ++j)
          for (int i = 0; i < m.columns; ++i) m.samples.push_back(static_cast<std::uint16_t>(rgbOf(i, j, f)[c] * scale));
    }
  }
}

// The forward equations of PS3.3 C.7.6.3.1.2 (full range), rounded: how a
// writer stores an RGB colour as YBR_FULL.
std::array<std::uint16_t, 3> ybrOf(std::array<std::uint16_t, 3> rgb) {
  const double r = rgb[0], g = rgb[1], b = rgb[2];
  const double y = 0.299 * r + 0.587 * g + 0.114 * b;
  const double cb = -0.168736 * r - 0.331264 * g + 0.5 * b + 128.0;
  const double cr = 0.5 * r - 0.418688 * g - 0.081312 * b + 128.0;
  const auto level = [](double v) { return static_cast<std::uint16_t>(std::clamp(std::round(v), 0.0, 255.0)); };
  return {level(y), level(cb), level(cr)};
}

class DicomColourFile : public test::TempDirTest {
 protected:
  fs::path save(const TestColourImage& m, const std::string& name, int instance = 1) {
    const fs::path p = dir_ / name;
    EXPECT_TRUE(test::writeColourImage(m, p, instance)) << p;
    return p;
  }
  std::string errorOf(const fs::path& p) {
    try {
      loadVolumeFile(p);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "<no error>";
  }
  // Every sample of every frame against rgbOf, within `tolerance` levels.
  void expectRgb(const VolumeSequence& seq, const TestColourImage& m, double tolerance = 0.0, int scale = 1) {
    ASSERT_EQ(seq.size(), static_cast<std::size_t>(m.frames));
    for (int f = 0; f < m.frames; ++f) {
      const Volume& v = *seq.step(static_cast<std::size_t>(f));
      ASSERT_EQ(v.channels(), 3);
      ASSERT_EQ(v.dimensions(), glm::ivec3(m.columns, m.rows, 1));
      for (int j = 0; j < m.rows; ++j)
        for (int i = 0; i < m.columns; ++i)
          for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(v.valueAt(i, j, 0, c), rgbOf(i, j, f)[c] * scale, tolerance)
                << "frame " << f << " pixel " << i << "," << j << " channel " << c;
    }
  }
};

TEST(DicomColour, YbrFullConvertsWithTheStandardsFullRangeEquations) {
  // Known values (pydicom's convert_color_space gives the same).
  struct Case {
    unsigned y, cb, cr, r, g, b;
  };
  for (const Case& k : {Case{255, 128, 128, 255, 255, 255}, Case{0, 128, 128, 0, 0, 0}, Case{128, 128, 128, 128, 128, 128},
                        Case{76, 85, 255, 254, 0, 0}, Case{150, 44, 21, 0, 255, 1}, Case{29, 255, 107, 0, 0, 254}}) {
    unsigned char rgb[3];
    ybrFullToRgb(k.y, k.cb, k.cr, rgb);
    EXPECT_EQ(rgb[0], k.r) << k.y << " " << k.cb << " " << k.cr;
    EXPECT_EQ(rgb[1], k.g) << k.y << " " << k.cb << " " << k.cr;
    EXPECT_EQ(rgb[2], k.b) << k.y << " " << k.cb << " " << k.cr;
  }
}

TEST_F(DicomColourFile, RgbInEachPlanarConfigurationIsThreeInterleavedChannels) {
  for (int planar : {0, 1}) {
    TestColourImage m;
    m.planar = planar;
    fillRgb(m);
    const fs::path sub = dir_ / ("planar" + std::to_string(planar));
    fs::create_directory(sub);
    const fs::path p = sub / "rgb.dcm";
    ASSERT_TRUE(test::writeColourImage(m, p));
    const nlohmann::json j = describeVolumeFile(p);
    EXPECT_EQ(j["channels"], 3) << j.dump();
    EXPECT_EQ(j["dimensions"], nlohmann::json({4, 2, 1}));
    EXPECT_EQ(j["voxel_type"], "uint8");
    EXPECT_EQ(j["photometric_interpretation"], "RGB");
    EXPECT_EQ(j["planar_configuration"], planar);
    EXPECT_EQ(describeVolumeFile(p, {}, false)["channels"], 3) << "the header alone says so";
    expectRgb(loadVolumeFile(p), m);
  }
}

TEST_F(DicomColourFile, ASeriesOfColourSlicesIsAColourVolume) {
  TestColourImage m;
  fillRgb(m);
  for (int k = 0; k < 3; ++k) {
    m.position = {0.0, 0.0, 2.0 * k};
    save(m, "slice" + std::to_string(k) + ".dcm", k + 1);
  }
  const VolumeSequence seq = loadVolumeFile(dir_);
  const Volume& v = *seq.step(0);
  ASSERT_EQ(v.dimensions(), glm::ivec3(4, 2, 3));
  ASSERT_EQ(v.channels(), 3);
  EXPECT_FLOAT_EQ(v.spacing().z, 2.0f);
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(v.valueAt(3, 1, k, c), rgbOf(3, 1, 0)[c]);
  EXPECT_EQ(describeVolumeFile(dir_)["channels"], 3);
}

TEST_F(DicomColourFile, YbrFullInEachPlanarConfigurationIsConvertedToRgb) {
  for (int planar : {0, 1}) {
    TestColourImage m;
    m.photometric = "YBR_FULL";
    m.planar = planar;
    m.frames = 2;
    for (int f = 0; f < m.frames; ++f) {
      std::vector<std::array<std::uint16_t, 3>> ybr;
      for (int j = 0; j < m.rows; ++j)
        for (int i = 0; i < m.columns; ++i) ybr.push_back(ybrOf(rgbOf(i, j, f)));
      for (std::size_t p = 0; p < ybr.size(); ++p)
        if (planar == 0) m.samples.insert(m.samples.end(), ybr[p].begin(), ybr[p].end());
      if (planar == 1)
        for (int c = 0; c < 3; ++c)
          for (const auto& s : ybr) m.samples.push_back(s[static_cast<std::size_t>(c)]);
    }
    const fs::path sub = dir_ / ("ybr" + std::to_string(planar));
    fs::create_directory(sub);
    const fs::path p = sub / "ybr.dcm";
    ASSERT_TRUE(test::writeColourImage(m, p));
    EXPECT_EQ(describeVolumeFile(p)["channels"], 3);
    // Rounding in both directions: within one level of the colour written.
    expectRgb(loadVolumeFile(p), m, 1.0);
  }
}

TEST_F(DicomColourFile, YbrFull422PairsShareTheirChroma) {
  TestColourImage m;
  m.photometric = "YBR_FULL_422";
  // Y1 Y2 Cb Cr for each two pixels: the pair (76, 150) shares Cb 85, Cr 255.
  m.samples = {76, 150, 85, 255, 255, 0, 128, 128, 29, 29, 255, 107, 128, 128, 128, 128};
  const fs::path p = save(m, "ybr422.dcm");
  const VolumeSequence seq = loadVolumeFile(p);
  const Volume& v = *seq.step(0);
  ASSERT_EQ(v.channels(), 3);
  const auto expect = [&](int i, int j, unsigned y, unsigned cb, unsigned cr) {
    unsigned char rgb[3];
    ybrFullToRgb(y, cb, cr, rgb);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(v.valueAt(i, j, 0, c), rgb[c]) << i << "," << j << " channel " << c;
  };
  expect(0, 0, 76, 85, 255);
  expect(1, 0, 150, 85, 255);
  expect(2, 0, 255, 128, 128);
  expect(3, 0, 0, 128, 128);
  expect(0, 1, 29, 255, 107);
  expect(1, 1, 29, 255, 107);
  expect(3, 1, 128, 128, 128);
  EXPECT_EQ(v.valueAt(0, 0, 0, 0), 254);  // the known value
}

TEST_F(DicomColourFile, RleColourOf8And16BitsDecodesEverySample) {
  for (int bits : {8, 16}) {
    TestColourImage m;
    m.bitsAllocated = bits;
    m.frames = 2;
    m.syntax = gdcm::TransferSyntax::RLELossless;
    const int scale = bits == 16 ? 257 : 1;  // 16-bit samples use both bytes
    fillRgb(m, scale);
    const fs::path sub = dir_ / ("rle" + std::to_string(bits));
    fs::create_directory(sub);
    const fs::path p = sub / "rle.dcm";
    ASSERT_TRUE(test::writeColourImage(m, p));
    const nlohmann::json j = describeVolumeFile(p);
    EXPECT_EQ(j["channels"], 3);
    EXPECT_EQ(j["voxel_type"], bits == 8 ? "uint8" : "uint16");
    expectRgb(loadVolumeFile(p), m, 0.0, scale);
  }
}

TEST_F(DicomColourFile, JpegBaselineColourIsReadWithinTheLossOfTheCodec) {
  TestColourImage m;
  m.columns = 16;
  m.rows = 16;
  m.syntax = gdcm::TransferSyntax::JPEGBaselineProcess1;
  // A smooth image: JPEG's loss stays a few levels.
  for (int j = 0; j < m.rows; ++j)
    for (int i = 0; i < m.columns; ++i)
      for (int c = 0; c < 3; ++c) m.samples.push_back(static_cast<std::uint16_t>(20 + 6 * i + 3 * j + 40 * c));
  const fs::path p = save(m, "jpeg.dcm");
  const VolumeSequence seq = loadVolumeFile(p);
  const Volume& v = *seq.step(0);
  ASSERT_EQ(v.channels(), 3);
  double worst = 0.0;
  for (int j = 0; j < m.rows; ++j)
    for (int i = 0; i < m.columns; ++i)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(v.valueAt(i, j, 0, c) - (20 + 6 * i + 3 * j + 40 * c)));
  EXPECT_LE(worst, 12.0) << "JPEG baseline of a smooth image";
  EXPECT_GT(v.valueRange().y, 150.0);
}

TEST_F(DicomColourFile, AMultiFrameColourFileIsATimeSeriesOfColourFrames) {
  TestColourImage m;
  m.frames = 3;
  fillRgb(m);
  const fs::path p = save(m, "cine.dcm");
  const nlohmann::json j = describeVolumeFile(p);
  EXPECT_EQ(j["channels"], 3);
  EXPECT_EQ(j["timesteps"], 3);
  expectRgb(loadVolumeFile(p), m);
}

TEST_F(DicomColourFile, AWrongSampleCountIsRefusedNamingTheFile) {
  struct Case {
    int samples;
    std::string photometric, says;
  };
  int n = 0;
  for (const Case& k : {Case{2, "RGB", "Samples per Pixel is 2"}, Case{4, "ARGB", "Samples per Pixel is 4"},
                        Case{1, "RGB", "RGB needs 3 samples per pixel, but Samples per Pixel is 1"},
                        Case{3, "MONOCHROME2", "MONOCHROME2 has 1 sample per pixel, but Samples per Pixel is 3"},
                        Case{3, "YBR_PARTIAL_420", "Voxflow reads RGB, YBR_FULL and YBR_FULL_422"}}) {
    TestColourImage m;
    m.samplesPerPixel = k.samples;
    m.photometric = k.photometric;
    m.samples.assign(static_cast<std::size_t>(m.columns * m.rows * k.samples), 9);
    const fs::path sub = dir_ / ("case" + std::to_string(n++));
    fs::create_directory(sub);
    const fs::path p = sub / "wrong_samples.dcm";
    ASSERT_TRUE(test::writeColourImage(m, p));
    const std::string e = errorOf(p);
    EXPECT_NE(e.find("wrong_samples.dcm"), std::string::npos) << e;
    EXPECT_NE(e.find(k.says), std::string::npos) << e;
  }
}

TEST_F(DicomColourFile, PixelDataOfOneSampleForThreeIsRefusedNamingTheFile) {
  TestColourImage m;
  m.samples.assign(static_cast<std::size_t>(m.columns * m.rows), 9);  // 8 bytes, the header needs 24
  const fs::path p = save(m, "short_rgb.dcm");
  const std::string e = errorOf(p);
  EXPECT_NE(e.find("short_rgb.dcm"), std::string::npos) << e;
  EXPECT_NE(e.find("holds 8 bytes of pixels, its header says 24"), std::string::npos) << e;
}

TEST_F(DicomColourFile, ThirtyTwoBitColourIsRefusedNotRoundedIntoFloats) {
  TestColourImage m;
  m.bitsAllocated = 16;
  fillRgb(m);
  const fs::path p = save(m, "ok16.dcm");
  EXPECT_EQ(describeVolumeFile(p)["voxel_type"], "uint16");
  DicomPixelFormat f;
  f.bitsAllocated = f.bitsStored = 32;
  try {
    dicomColourOf("x.dcm", 3, "RGB", 0, f);
    FAIL() << "32-bit colour was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("32-bit colour samples"), std::string::npos) << e.what();
  }
}

TEST(DicomRle, ASegmentThatDecodesShortOrAHeaderOfOtherSegmentsIsRefused) {
  const std::vector<std::uint16_t> rgb = {1, 2, 3, 4, 5, 6};  // two pixels
  std::vector<char> frame = test::rleFrame(rgb, 3, 1);
  std::vector<char> out(6);
  decodeRleFrame(frame.data(), frame.size(), 2, 3, 1, out.data(), "f");
  EXPECT_EQ(std::vector<char>(out.begin(), out.end()), (std::vector<char>{1, 2, 3, 4, 5, 6}));
  try {
    decodeRleFrame(frame.data(), frame.size(), 3, 3, 1, out.data(), "three.dcm: RLE fragment 1");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("three.dcm: RLE fragment 1: RLE segment 1 decodes to 2 bytes for 3 pixels"),
              std::string::npos)
        << e.what();
  }
  try {
    decodeRleFrame(frame.data(), frame.size(), 2, 3, 2, out.data(), "wide.dcm");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has 3 RLE segments, not 6"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace voxflow
