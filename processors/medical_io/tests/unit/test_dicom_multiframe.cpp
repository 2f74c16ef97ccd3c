// Multi-frame DICOM: enhanced MR files with per-frame functional groups
// (a time series of stacks, one stack, refusals naming the frames) and
// classic cine files (2D+t), written here with GDCM's writer
// (dicom_multiframe_writer.h) with known geometry and values, then read back
// through the registry as a user's file is: dimensions, time steps and
// their times, spacing, model_to_world and every voxel value. Also the
// frame-layout rules (dicom_frames.h) on frames with known positions.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gdcmReader.h>
#include <gdcmWriter.h>
#include <gtest/gtest.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "medical_io/tests/unit/dicom_multiframe_writer.h"
#include "medical_io/tests/unit/dicom_slice_writer.h"
#include "temp_dir_test.h"
#include "medical_io/dicom/dicom_decode.h"
#include "medical_io/dicom/dicom_frames.h"
#include "medical_io/dicom/dicom_native.h"
#include "medical_io/dicom/dicom_pixels.h"
#include "medical_io/dicom/dicom_prescan.h"
#include "voxflow/io/volume_file.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;
using test::TestFrame;
using test::TestMultiFrame;

// The stored value of pixel (i, j) of slice k at time step t: unique per voxel.
std::int16_t stored(int i, int j, int k, int t) { return static_cast<std::int16_t>(400 * t + 100 * k + 10 * j + i - 500); }

// An oblique stack: rows along +y, columns down -z, tilted towards +x.
const glm::dvec3 kRow(0.0, 1.0, 0.0), kColumn(0.6, 0.0, -0.8);
const glm::dvec3 kNormal = glm::cross(kRow, kColumn);
const glm::dvec3 kFirst(-20.0, 10.0, 30.0);
constexpr double kSliceSpacing = 2.5;

TestMultiFrame stackSeries(int slices, int steps) {
  TestMultiFrame m;
  m.rowDirection = kRow;
  m.columnDirection = kColumn;
  m.slope = 2.0;
  m.intercept = -1.0;
  // Stored time-major, slices in reverse, as scanners need not sort them.
  for (int t = 0; t < steps; ++t)
    for (int k = slices - 1; k >= 0; --k) {
      TestFrame f;
      f.position = kFirst + kNormal * (kSliceSpacing * k);
      if (steps > 1) {
        f.temporalIndex = t + 1;
        f.triggerDelayMs = 400.0 * t + 20.0;
      }
      for (int j = 0; j < m.rows; ++j)
        for (int i = 0; i < m.columns; ++i) f.pixels.push_back(stored(i, j, k, t));
      m.frames.push_back(f);
    }
  return m;
}

double voxel(const Volume& v, int i, int j, int k) { return v.valueAt(i, j, k); }

// Voxel (i, j, k)'s centre through the volume's transform.
glm::dvec3 centre(const Volume& v, int i, int j, int k) {
  const glm::dvec3 d(v.dimensions());
  return glm::dvec3(glm::dmat4(v.modelToWorld()) * glm::dvec4((i + 0.5) / d.x, (j + 0.5) / d.y, (k + 0.5) / d.z, 1.0));
}

class DicomMultiFrameFile : public test::TempDirTest {
 protected:
  fs::path save(const TestMultiFrame& m, const std::string& name = "multi.dcm") {
    const fs::path p = dir_ / name;
    EXPECT_TRUE(test::writeMultiFrame(m, p)) << p;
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
};

TEST_F(DicomMultiFrameFile, EnhancedTemporalPositionsBecomeATimeSeriesOfSortedStacks) {
  const fs::path p = save(stackSeries(3, 2));
  std::vector<float> progress;
  VolumeReadOptions options;
  options.progress = [&](float f, std::string_view) { progress.push_back(f); };
  const VolumeSequence seq = loadVolumeFile(p, options);
  ASSERT_EQ(seq.size(), 2u);
  EXPECT_NEAR(seq.time(0), 0.0, 1e-12);
  EXPECT_NEAR(seq.time(1), 0.4, 1e-12);  // trigger delays 20 ms and 420 ms, from the first step on
  EXPECT_GE(progress.size(), 6u) << "a report per frame";
  for (int t = 0; t < 2; ++t) {
    const Volume& v = *seq.step(t);
    ASSERT_EQ(v.dimensions(), glm::ivec3(4, 3, 3));
    EXPECT_EQ(v.voxelType(), VoxelType::Int16);  // 12 bits stored, slope 2, intercept -1: fits int16
    EXPECT_NEAR(v.spacing().x, 0.5, 1e-6);
    EXPECT_NEAR(v.spacing().y, 0.75, 1e-6);
    EXPECT_NEAR(v.spacing().z, kSliceSpacing, 1e-5);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
          EXPECT_EQ(voxel(v, i, j, k), 2.0 * stored(i, j, k, t) - 1.0) << i << "," << j << "," << k << " t" << t;
          const glm::dvec3 expected = kFirst + kNormal * (kSliceSpacing * k) + kRow * (0.5 * i) + kColumn * (0.75 * j);
          EXPECT_NEAR(glm::length(centre(v, i, j, k) - expected), 0.0, 1e-4) << i << "," << j << "," << k;
        }
  }
}

TEST_F(DicomMultiFrameFile, CompressedPixelDataDecodesToTheSameVoxels) {
  // The native file is read frame by frame from the file, the RLE one
  // decoded by GDCM: both must give every voxel.
  TestMultiFrame m = stackSeries(3, 2);
  const VolumeSequence native = loadVolumeFile(save(m, "native.dcm"));
  m.rle = true;
  const fs::path p = save(m, "rle.dcm");
  std::ifstream in(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NE(bytes.find("1.2.840.10008.1.2.5"), std::string::npos) << "RLE Lossless transfer syntax";
  const VolumeSequence rle = loadVolumeFile(p);
  ASSERT_EQ(rle.size(), 2u);
  for (int t = 0; t < 2; ++t) {
    ASSERT_EQ(rle.step(t)->dimensions(), glm::ivec3(4, 3, 3));
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
          EXPECT_EQ(voxel(*rle.step(t), i, j, k), 2.0 * stored(i, j, k, t) - 1.0) << i << "," << j << "," << k;
          EXPECT_EQ(voxel(*rle.step(t), i, j, k), voxel(*native.step(t), i, j, k));
        }
  }
}

TEST_F(DicomMultiFrameFile, BitsAboveBitsStoredAreIgnoredAndTheSignComesFromTheHighBit) {
  TestMultiFrame m = stackSeries(2, 1);
  for (auto& f : m.frames)
    for (auto& p : f.pixels) p = static_cast<std::int16_t>((static_cast<std::uint16_t>(p) & 0x0FFFu) | 0xA000u);
  const VolumeSequence seq = loadVolumeFile(save(m));
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 4; ++i) EXPECT_EQ(voxel(*seq.step(0), i, 1, k), 2.0 * stored(i, 1, k, 0) - 1.0);
}

TEST_F(DicomMultiFrameFile, ADimensionIndexOnTheTriggerDelayIsTheTimeAxis) {
  TestMultiFrame m = stackSeries(2, 3);
  for (auto& f : m.frames) {
    f.dimensionTime = static_cast<std::uint32_t>(*f.temporalIndex);
    f.temporalIndex.reset();  // only the dimension index says which step a frame is
  }
  const fs::path p = save(m);
  const VolumeSequence seq = loadVolumeFile(p);
  ASSERT_EQ(seq.size(), 3u);
  EXPECT_NEAR(seq.time(2), 0.8, 1e-12);
  EXPECT_EQ(seq.step(0)->dimensions(), glm::ivec3(4, 3, 2));
  EXPECT_EQ(voxel(*seq.step(2), 3, 2, 1), 2.0 * stored(3, 2, 1, 2) - 1.0);
}

TEST_F(DicomMultiFrameFile, TriggerDelaysAloneSplitFramesThatShareAPosition) {
  TestMultiFrame m = stackSeries(2, 2);
  for (auto& f : m.frames) f.temporalIndex.reset();
  const VolumeSequence seq = loadVolumeFile(save(m));
  ASSERT_EQ(seq.size(), 2u);
  EXPECT_NEAR(seq.time(1), 0.4, 1e-12);
  EXPECT_EQ(voxel(*seq.step(1), 0, 0, 1), 2.0 * stored(0, 0, 1, 1) - 1.0);
}

TEST_F(DicomMultiFrameFile, FramesWithoutTemporalInformationAreOneVolume) {
  TestMultiFrame m = stackSeries(5, 1);
  m.perFrameRescale = true;  // slope 2 + frame index: float32 out, each frame its own rescale
  const fs::path p = save(m);
  const VolumeSequence seq = loadVolumeFile(p);
  ASSERT_EQ(seq.size(), 1u);
  const Volume& v = *seq.step(0);
  ASSERT_EQ(v.dimensions(), glm::ivec3(4, 3, 5));
  EXPECT_EQ(v.voxelType(), VoxelType::Float32);
  for (int k = 0; k < 5; ++k) {
    const int frame = 4 - k;  // written in reverse
    EXPECT_FLOAT_EQ(static_cast<float>(voxel(v, 1, 2, k)), static_cast<float>((2.0 + frame) * stored(1, 2, k, 0) - 1.0));
  }
  EXPECT_NEAR(glm::length(centre(v, 0, 0, 4) - (kFirst + kNormal * (4 * kSliceSpacing))), 0.0, 1e-4);
}

TEST_F(DicomMultiFrameFile, DescribeGivesFramesStepsAndTimesFromTheHeader) {
  const fs::path p = save(stackSeries(3, 2));
  const auto j = describeVolumeFile(p, {}, false);
  EXPECT_EQ(j["format"], "dicom");
  EXPECT_EQ(j["multiframe"], "enhanced");
  EXPECT_EQ(j["frames"], 6);
  EXPECT_EQ(j["timesteps"], 2);
  EXPECT_EQ(j["dimensions"], nlohmann::json({4, 3, 3}));
  ASSERT_EQ(j["times"].size(), 2u);
  EXPECT_NEAR(j["times"][1].get<double>(), 0.4, 1e-12);
  EXPECT_EQ(j["time_source"], "Nominal Cardiac Trigger Delay Time (0020,9153)");
  EXPECT_NEAR(j["spacing"][2].get<double>(), kSliceSpacing, 1e-5);
  EXPECT_FALSE(j.contains("min")) << "header only";
  EXPECT_EQ(j["series"][0]["frames"], 6);
  const auto withRange = describeVolumeFile(p, {}, true);
  EXPECT_EQ(withRange["min"], 2 * stored(0, 0, 0, 0) - 1);
  EXPECT_EQ(withRange["max"], 2 * stored(3, 2, 2, 1) - 1);
}

TEST_F(DicomMultiFrameFile, UnevenAndIncompleteStacksAreRefusedNamingTheFrames) {
  TestMultiFrame uneven = stackSeries(4, 1);
  uneven.frames[0].position += kNormal * 3.0;  // the last slice (written first) 3 mm too far
  const std::string u = errorOf(save(uneven, "uneven.dcm"));
  EXPECT_NE(u.find("uneven.dcm"), std::string::npos) << u;
  EXPECT_NE(u.find("non-uniform slice spacing"), std::string::npos) << u;
  EXPECT_NE(u.find("frame 1"), std::string::npos) << u;

  TestMultiFrame incomplete = stackSeries(3, 2);
  incomplete.frames.pop_back();
  const std::string i = errorOf(save(incomplete, "incomplete.dcm"));
  EXPECT_NE(i.find("time step 2"), std::string::npos) << i;
  EXPECT_NE(i.find("has 2 frames"), std::string::npos) << i;

  TestMultiFrame together = stackSeries(3, 1);
  together.frames[2].position = together.frames[1].position;  // two frames at one place, no time to tell them apart
  const std::string t = errorOf(save(together, "together.dcm"));
  EXPECT_NE(t.find("frame 2 and frame 3"), std::string::npos) << t;
}

TestMultiFrame cine(int frames) {
  TestMultiFrame m;
  m.enhanced = false;
  m.columns = 5;
  m.rows = 2;
  for (int t = 0; t < frames; ++t) {
    TestFrame f;
    f.position = {10.0, -5.0, 2.0};
    for (int j = 0; j < m.rows; ++j)
      for (int i = 0; i < m.columns; ++i) f.pixels.push_back(stored(i, j, 0, t));
    m.frames.push_back(f);
  }
  return m;
}

TEST_F(DicomMultiFrameFile, ClassicCineIsATimeSeriesOfSingleSlicesWithFrameTime) {
  TestMultiFrame m = cine(4);
  m.frameTimeMs = 33.0;
  const VolumeSequence seq = loadVolumeFile(save(m));
  ASSERT_EQ(seq.size(), 4u);
  for (std::size_t t = 0; t < 4; ++t) {
    EXPECT_NEAR(seq.time(t), 0.033 * static_cast<double>(t), 1e-12);
    const Volume& v = *seq.step(t);
    ASSERT_EQ(v.dimensions(), glm::ivec3(5, 2, 1));
    EXPECT_EQ(voxel(v, 4, 1, 0), stored(4, 1, 0, static_cast<int>(t)));
    EXPECT_NEAR(glm::length(centre(v, 2, 1, 0) - glm::dvec3(10.0 + 0.5 * 2, -5.0 + 0.75, 2.0)), 0.0, 1e-4);
  }
  const auto j = describeVolumeFile(save(m, "cine.dcm"), {}, false);
  EXPECT_EQ(j["multiframe"], "classic");
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["timesteps"], 4);
  EXPECT_EQ(j["dimensions"], nlohmann::json({5, 2, 1}));
  EXPECT_EQ(j["time_source"], "Frame Time (0018,1063)");
}

TEST_F(DicomMultiFrameFile, FrameTimeVectorGivesTheIncrementsBetweenFrames) {
  TestMultiFrame m = cine(4);
  m.frameTimeVectorMs = {0.0, 30.0, 50.0, 20.0};
  const VolumeSequence seq = loadVolumeFile(save(m));
  ASSERT_EQ(seq.size(), 4u);
  EXPECT_NEAR(seq.time(1), 0.03, 1e-12);
  EXPECT_NEAR(seq.time(2), 0.08, 1e-12);
  EXPECT_NEAR(seq.time(3), 0.10, 1e-12);
}

TEST_F(DicomMultiFrameFile, CineWithoutFrameTimeStepsOneSecondAndSaysSo) {
  const fs::path p = save(cine(3));
  const VolumeSequence seq = loadVolumeFile(p);
  ASSERT_EQ(seq.size(), 3u);
  EXPECT_EQ(seq.time(2), 2.0);
  EXPECT_EQ(describeVolumeFile(p, {}, false)["time_source"], "none: 1 s steps");
}

TEST_F(DicomMultiFrameFile, ACancelledReadThrowsOutOfTheReader) {
  const fs::path p = save(stackSeries(3, 2));
  VolumeReadOptions options;
  int calls = 0;
  options.progress = [&](float, std::string_view) {
    if (++calls == 3) throw std::runtime_error("cancelled");
  };
  EXPECT_THROW(loadVolumeFile(p, options), std::runtime_error);
  EXPECT_EQ(calls, 3);
}

// Native pixel data is copied from the file where the pre-scan found it
// (dicom_native.h); GDCM decodes the rest (dicom_decode.h). The two must
// give the same volume, bit for bit, in every uncompressed syntax and pixel
// format, big endian included, for slice series and multi-frame files:
// each slice of the loaded volume is compared with GDCM's decoding of its
// file (rescaled the same way) and with the values written.
struct NativeCase {
  int allocated, stored;
  bool isSigned, words;
  double slope, intercept;
};

// Pixel words with every bit pattern class: the extremes of the stored
// range, and bits above Bits Stored set (they must be masked off).
std::vector<std::uint32_t> wordsFor(const NativeCase& c, std::size_t n, std::uint32_t seed) {
  std::vector<std::uint32_t> w(n);
  const std::uint64_t cellMask = c.allocated == 32 ? 0xFFFFFFFFull : (1ull << c.allocated) - 1;
  for (std::size_t i = 0; i < n; ++i) {
    seed = seed * 1664525u + 1013904223u;
    w[i] = static_cast<std::uint32_t>((seed ^ (seed >> 13)) & cellMask);
  }
  const std::uint64_t storedMask = c.stored == 32 ? 0xFFFFFFFFull : (1ull << c.stored) - 1;
  w[0] = static_cast<std::uint32_t>(storedMask);                        // all stored bits: the most negative +1 or the top
  w[1] = static_cast<std::uint32_t>(cellMask & ~(storedMask >> 1));     // the sign bit and the garbage above it
  w[2] = 0;
  return w;
}

// What a word means: the stored bits, sign-extended, rescaled.
double truth(const NativeCase& c, std::uint32_t word) {
  const std::uint64_t mask = c.stored == 32 ? 0xFFFFFFFFull : (1ull << c.stored) - 1;
  std::int64_t v = static_cast<std::int64_t>(word & mask);
  if (c.isSigned && (v >> (c.stored - 1)) & 1) v -= static_cast<std::int64_t>(1ull << c.stored);
  return static_cast<double>(v) * c.slope + c.intercept;
}

TEST_F(DicomMultiFrameFile, NativePixelsCopiedFromTheFileAreGdcmsDecodingBitForBit) {
  const std::vector<std::pair<std::string, gdcm::TransferSyntax::TSType>> syntaxes = {
      {"implicit-le", gdcm::TransferSyntax::ImplicitVRLittleEndian},
      {"explicit-le", gdcm::TransferSyntax::ExplicitVRLittleEndian},
      {"explicit-be", gdcm::TransferSyntax::ExplicitVRBigEndian},
      {"deflated", gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian}};
  const std::vector<NativeCase> cases = {
      {8, 8, false, false, 1.0, 0.0},  {8, 7, true, false, 1.0, 0.0},  {8, 8, false, true, 1.0, 0.0},
      {16, 16, true, false, 1.0, 0.0}, {16, 12, false, false, 1.0, -1024.0}, {16, 12, true, false, 1.0, 0.0},
      {16, 16, false, false, 1.0, 0.0}, {16, 10, true, false, 0.5, 3.0}, {32, 32, false, false, 1.0, 0.0},
      {32, 20, true, false, 1.0, 0.0}, {32, 32, true, false, 2.0, -7.0}};
  constexpr int kColumns = 5, kRows = 3, kSlices = 3;  // odd sizes: 8-bit OW words straddle rows
  int folder = 0;
  for (const auto& [syntaxName, syntax] : syntaxes) {
    for (const NativeCase& c : cases) {
      // GDCM's writer swaps a big endian 32-bit cell word by word, which is
      // not how the standard stores it (dicom_native.cpp); the peer test
      // (tests/python/test_peers.py, pydicom's rtdose_expb.dcm) checks
      // those cells against pydicom instead.
      if (syntax == gdcm::TransferSyntax::ExplicitVRBigEndian && c.allocated == 32) continue;
      const std::string what = syntaxName + " " + std::to_string(c.allocated) + "/" + std::to_string(c.stored) +
                               (c.isSigned ? " signed" : " unsigned") + (c.words ? " OW" : "");
      SCOPED_TRACE(what);
      const DicomPixelFormat format{c.allocated, c.stored, c.isSigned};
      // A series of slices (written in reverse: the reader sorts them), and
      // one multi-frame file of the same frames.
      const fs::path series = dir_ / ("series" + std::to_string(folder++));
      fs::create_directories(series);
      std::vector<std::vector<std::uint32_t>> slices;
      test::TestImage multi;
      multi.frames = kSlices;
      for (int k = kSlices - 1; k >= 0; --k) {
        test::TestImage m;
        m.columns = kColumns;
        m.rows = kRows;
        m.bitsAllocated = c.allocated;
        m.bitsStored = c.stored;
        m.isSigned = c.isSigned;
        m.wordsFor8Bit = c.words;
        m.slope = c.slope;
        m.intercept = c.intercept;
        m.syntax = syntax;
        m.position = {0.0, 0.0, 2.0 * k};
        m.words = wordsFor(c, kColumns * kRows, static_cast<std::uint32_t>(97 * k + folder));
        ASSERT_TRUE(test::writeImage(m, series / ("s" + std::to_string(k) + ".dcm"), k + 1));
        multi = m;
      }
      for (int k = 0; k < kSlices; ++k)
        slices.push_back(wordsFor(c, kColumns * kRows, static_cast<std::uint32_t>(97 * k + folder)));
      multi.frames = kSlices;
      multi.seriesUid += ".7";
      multi.words.clear();
      for (const auto& s : slices) multi.words.insert(multi.words.end(), s.begin(), s.end());
      const fs::path multiFile = dir_ / ("multi" + std::to_string(folder) + ".dcm");
      ASSERT_TRUE(test::writeImage(multi, multiFile));

      const VolumeSequence read = loadVolumeFile(series);
      ASSERT_EQ(read.size(), 1u);
      const Volume& v = *read.step(0);
      ASSERT_EQ(v.dimensions(), glm::ivec3(kColumns, kRows, kSlices));
      const VolumeSequence cine = loadVolumeFile(multiFile);
      ASSERT_EQ(cine.size(), static_cast<std::size_t>(kSlices));
      const std::size_t sliceBytes = static_cast<std::size_t>(kColumns * kRows) * voxelSize(v.voxelType());
      for (int k = 0; k < kSlices; ++k) {
        const fs::path file = series / ("s" + std::to_string(k) + ".dcm");
        // The copy from the file is what is tested: every native file takes
        // it but a big endian one of 8-bit words in frames of an odd size
        // (words straddle frames), which GDCM decodes.
        std::optional<io::DicomPixelDataSpan> span;
        ASSERT_FALSE(io::dicomElementProblem(file, &span));
        const bool oddWords = syntax == gdcm::TransferSyntax::ExplicitVRBigEndian && c.words;
        const bool native = syntax != gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian && !oddWords;
        EXPECT_EQ(span && nativeFramesReadable(*span, format, kColumns * kRows * c.allocated / 8), native);
        const std::vector<char> decoded = decodeDicomPixels(file, format, kColumns, kRows, 1);
        std::vector<std::byte> expected(sliceBytes);
        rescalePixels(decoded.data(), kColumns * kRows, format, {c.slope, c.intercept}, v.voxelType(), expected.data());
        const std::byte* got = v.bytes().data() + k * sliceBytes;
        EXPECT_TRUE(std::equal(expected.begin(), expected.end(), got)) << "slice " << k << " differs from GDCM's";
        ASSERT_EQ(cine.step(k)->voxelType(), v.voxelType());
        const std::byte* frame = cine.step(k)->bytes().data();
        EXPECT_TRUE(std::equal(expected.begin(), expected.end(), frame)) << "frame " << k << " differs from GDCM's";
        for (int j = 0; j < kRows; ++j)
          for (int i = 0; i < kColumns; ++i) {
            const double want = truth(c, slices[k][j * kColumns + i]);
            const double tolerance = v.voxelType() == VoxelType::Float32 ? std::abs(want) * 1e-7 : 0.0;
            ASSERT_NEAR(voxel(v, i, j, k), want, tolerance) << "voxel " << i << "," << j << "," << k;
          }
      }
    }
  }
}

// Compressed slices: GDCM is handed the fragments the pre-scan found, not
// the file; the volume must be what GDCM's decoding of the whole file gives.
TEST_F(DicomMultiFrameFile, CompressedSlicesAreDecodedFromTheirFragmentsAlone) {
  for (const NativeCase& c : {NativeCase{16, 12, true, false, 1.0, -1024.0}, NativeCase{8, 8, false, false, 1.0, 0.0},
                              NativeCase{32, 32, false, false, 1.0, 0.0}}) {
    SCOPED_TRACE(std::to_string(c.allocated) + "/" + std::to_string(c.stored));
    const fs::path series = dir_ / ("rle" + std::to_string(c.allocated));
    fs::create_directories(series);
    const DicomPixelFormat format{c.allocated, c.stored, c.isSigned};
    std::vector<std::vector<std::uint32_t>> words;
    for (int k = 0; k < 3; ++k) {
      test::TestImage m;
      m.columns = 6;
      m.rows = 4;
      m.bitsAllocated = c.allocated;
      m.bitsStored = c.stored;
      m.isSigned = c.isSigned;
      m.intercept = c.intercept;
      m.syntax = gdcm::TransferSyntax::RLELossless;
      m.position = {0.0, 0.0, 1.5 * k};
      m.words = wordsFor(c, 24, static_cast<std::uint32_t>(31 * k + c.allocated));
      words.push_back(m.words);
      ASSERT_TRUE(test::writeImage(m, series / ("s" + std::to_string(k) + ".dcm"), k + 1));
    }
    const VolumeSequence read = loadVolumeFile(series);
    const Volume& v = *read.step(0);
    ASSERT_EQ(v.dimensions(), glm::ivec3(6, 4, 3));
    const std::size_t sliceBytes = 24 * voxelSize(v.voxelType());
    for (int k = 0; k < 3; ++k) {
      const fs::path file = series / ("s" + std::to_string(k) + ".dcm");
      std::optional<io::DicomPixelDataSpan> span;
      ASSERT_FALSE(io::dicomElementProblem(file, &span));
      ASSERT_TRUE(span && span->encapsulated);
      EXPECT_EQ(span->transferSyntax, "1.2.840.10008.1.2.5");
      const std::vector<char> whole = decodeDicomPixels(file, format, 6, 4, 1);          // GDCM reads the file
      const std::vector<char> fragments = decodeDicomPixels(file, format, 6, 4, 1, span);  // the fragments alone
      EXPECT_EQ(whole, fragments);
      std::vector<std::byte> expected(sliceBytes);
      rescalePixels(whole.data(), 24, format, {c.slope, c.intercept}, v.voxelType(), expected.data());
      EXPECT_TRUE(std::equal(expected.begin(), expected.end(), v.bytes().data() + k * sliceBytes)) << "slice " << k;
      for (int i = 0; i < 24; ++i) {
        const double want = truth(c, words[k][i]);  // float32 voxels for 32-bit pixels: to float's precision
        ASSERT_NEAR(voxel(v, i % 6, i / 6, k), want, std::abs(want) * 1e-7) << "voxel " << i << " of slice " << k;
      }
    }
  }
}

TEST_F(DicomMultiFrameFile, NativePixelDataShorterThanTheHeaderSaysIsRefusedNamingTheFile) {
  // 4 x 3 pixels of 16 bits written, 4 x 4 claimed: the copy from the file
  // refuses it as GDCM's decoding did.
  test::TestImage m;
  m.words.assign(4 * 3, 7);
  m.rows = 4;
  const fs::path claimed = dir_ / "claims.dcm";
  ASSERT_TRUE(test::writeImage(m, claimed));
  const std::string e = errorOf(claimed);
  EXPECT_NE(e.find("claims.dcm"), std::string::npos) << e;
  EXPECT_NE(e.find("holds 24 bytes of pixels, its header says 32"), std::string::npos) << e;
}

TEST_F(DicomMultiFrameFile, AFrameCountTheFileCannotHoldIsRefusedBeforeTheFrameTableIsBuilt) {
  // A fuzzer's find: a small cine claiming ten million frames made the
  // header scan build a frame table of gigabytes before any pixel was read.
  const fs::path p = save(cine(2), "claims-frames.dcm");
  gdcm::Reader reader;
  reader.SetFileName(p.c_str());
  ASSERT_TRUE(reader.Read());
  test::putText(reader.GetFile().GetDataSet(), 0x0028, 0x0008, gdcm::VR::IS, "9999999");
  gdcm::Writer writer;
  writer.SetFile(reader.GetFile());
  writer.SetFileName(p.c_str());
  ASSERT_TRUE(writer.Write());
  for (bool withPixels : {false, true}) {
    std::string e = "<no error>";
    try {
      describeVolumeFile(p, {}, withPixels);
    } catch (const std::exception& ex) {
      e = ex.what();
    }
    EXPECT_NE(e.find("claims-frames.dcm: Number of Frames (9999999) is more than the file's"), std::string::npos)
        << e;
  }
}

// The layout rules on frames alone.
DicomFrame frameAt(int index, glm::dvec3 position) {
  DicomFrame f;
  f.slice.name = "frame " + std::to_string(index);
  f.slice.position = position;
  f.slice.hasPosition = true;
  f.slice.columns = 2;
  f.slice.rows = 2;
  return f;
}

TEST(DicomFrames, TimesThatDoNotIncreaseFallBackToOneSecondSteps) {
  std::vector<DicomFrame> frames;
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 2; ++k) {
      DicomFrame f = frameAt(2 * t + k + 1, {0, 0, 3.0 * k});
      f.temporalIndex = t;
      f.time = 5.0 - t;  // decreasing: not a clock
      frames.push_back(f);
    }
  const DicomFrameLayout l = volumesFromFrames(frames, "f.dcm", 1.0, "test");
  ASSERT_EQ(l.steps.size(), 2u);
  EXPECT_FALSE(l.timesKnown);
  EXPECT_EQ(l.steps[1].time, 1.0);
  EXPECT_EQ(l.steps[1].frames, (std::vector<std::size_t>{2, 3}));
  EXPECT_NEAR(l.steps[0].geometry.spacing.z, 3.0, 1e-12);
}

TEST(DicomFrames, ACineIsOneStepPerFrameOfDepthOne) {
  DicomSlice image = frameAt(1, {1, 2, 3}).slice;
  const DicomFrameLayout l = cineFromFrames(image, 3, {0.0, 0.5, 1.5}, "c.dcm", 4.0, "test");
  ASSERT_EQ(l.steps.size(), 3u);
  EXPECT_TRUE(l.timesKnown);
  EXPECT_EQ(l.steps[2].time, 1.5);
  EXPECT_EQ(l.steps[2].frames, std::vector<std::size_t>{2});
  EXPECT_EQ(l.steps[0].geometry.dimensions, glm::ivec3(2, 2, 1));
  EXPECT_EQ(l.steps[0].geometry.spacing.z, 4.0);
}

}  // namespace
}  // namespace voxflow
