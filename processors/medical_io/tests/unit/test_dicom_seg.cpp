// DICOM SEG (dicom_seg.h): segmentations written here (dicom_seg_writer.h)
// with three segments, binary and fractional, read back through the
// registry as `voxflow info` reads them: the grid from the frames'
// positions (gaps filled with background), the label table's names,
// colours (CIELab to sRGB, tested on known colours) and terminology, every
// voxel; overlapping segments in layers (segment_layers.h): all layers read
// at once, one per channel, or each layer alone; and the refusals: frames
// off the grid, mixed orientations, a frame of an unlisted segment, more
// layers than a label map holds.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "medical_io/dicom/dicom_cielab.h"
#include "medical_io/dicom/dicom_seg.h"
#include "medical_io/segmentation/segment_layers.h"
#include "medical_io/tests/unit/dicom_seg_writer.h"
#include "medical_io/tests/unit/read_with_module.h"
#include "temp_dir_test.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;
using test::TestSeg;
using test::TestSegFrame;
using test::TestSegment;

// sRGB red, white and green in DICOM-scaled CIELab (D65): L* * 65535 / 100,
// (a* + 128) * 65535 / 255.
constexpr std::array<std::uint16_t, 3> kRed{34891, 53480, 50167}, kWhite{65535, 32896, 32896},
    kGreen{57497, 10747, 54273};

// A 4 x 3 frame whose pixels are 1 where `on(i, j)`.
template <typename F>
std::vector<std::uint8_t> mask(F on, std::uint8_t value = 1) {
  std::vector<std::uint8_t> p;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) p.push_back(on(i, j) ? value : 0);
  return p;
}

// Three segments on slices z = 10, 12 and 16 mm (none at 14: a gap).
TestSeg threeSegments() {
  TestSeg m;
  m.segments = {TestSegment{1, "Liver", kRed, "10200004", "SCT", "Liver"},
                TestSegment{2, "Spleen", kGreen, "78961009", "SCT", "Spleen"},
                TestSegment{3, "Tumour", std::nullopt, "108369006", "SCT", "Neoplasm"}};
  // Frames out of order, as writers need not sort them.
  m.frames = {TestSegFrame{2, {0, 0, 12}, std::nullopt, mask([](int i, int) { return i >= 2; })},
              TestSegFrame{1, {0, 0, 10}, std::nullopt, mask([](int i, int j) { return i < 2 && j < 2; })},
              TestSegFrame{3, {0, 0, 16}, std::nullopt, mask([](int, int j) { return j == 2; })},
              TestSegFrame{3, {0, 0, 10}, std::nullopt, mask([](int i, int j) { return i == 3 && j == 2; })}};
  return m;
}

glm::dvec3 centre(const Volume& v, int i, int j, int k) {
  const glm::dvec3 d(v.dimensions());
  return glm::dvec3(glm::dmat4(v.modelToWorld()) * glm::dvec4((i + 0.5) / d.x, (j + 0.5) / d.y, (k + 0.5) / d.z, 1.0));
}

class DicomSegFile : public test::TempDirTest {
 protected:
  fs::path save(const TestSeg& m, const std::string& name = "seg.dcm") {
    const fs::path sub = dir_ / (name + ".d");
    fs::create_directory(sub);
    const fs::path p = sub / name;
    EXPECT_TRUE(test::writeSeg(m, p)) << p;
    return p;
  }
  std::string errorOf(const fs::path& p, const VolumeReadOptions& options = {}) {
    try {
      loadVolumeFile(p, options);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "<no error>";
  }
};

TEST(DicomCieLab, KnownColoursConvertToSrgb) {
  const auto near = [](glm::vec3 got, glm::vec3 want, float tolerance) {
    return glm::all(glm::lessThanEqual(glm::abs(got - want), glm::vec3(tolerance)));
  };
  EXPECT_TRUE(near(dicomLabToSrgb(kWhite[0], kWhite[1], kWhite[2]), glm::vec3(1.0f), 1.0f / 255.0f));
  EXPECT_TRUE(near(dicomLabToSrgb(0, 32896, 32896), glm::vec3(0.0f), 1.0f / 255.0f));
  EXPECT_TRUE(near(dicomLabToSrgb(kRed[0], kRed[1], kRed[2]), glm::vec3(1, 0, 0), 1.0f / 255.0f));
  EXPECT_TRUE(near(dicomLabToSrgb(kGreen[0], kGreen[1], kGreen[2]), glm::vec3(0, 1, 0), 1.0f / 255.0f));
  // L* 50 is sRGB 0.4663 grey (Y = (66/116)^3 = 0.1842).
  EXPECT_TRUE(near(dicomLabToSrgb(32768, 32896, 32896), glm::vec3(0.4663f), 0.002f));
  const glm::dvec3 lab = dicomLabToLab(65535, 0, 65535);
  EXPECT_DOUBLE_EQ(lab.x, 100.0);
  EXPECT_DOUBLE_EQ(lab.y, -128.0);
  EXPECT_DOUBLE_EQ(lab.z, 127.0);
}

TEST_F(DicomSegFile, ThreeSegmentsBecomeALabelMapOnTheGridOfTheirPositions) {
  const fs::path p = save(threeSegments());
  const nlohmann::json j = describeVolumeFile(p);
  EXPECT_EQ(j["format"], "dicom");
  EXPECT_EQ(j["segmentation"], "BINARY");
  EXPECT_EQ(j["dimensions"], nlohmann::json({4, 3, 4})) << "z 10, 12, (14), 16: " << j.dump();
  EXPECT_EQ(j["spacing"], nlohmann::json({0.5, 0.75, 2.0}));
  EXPECT_EQ(j["channels"], 1);
  EXPECT_EQ(j["voxel_type"], "uint8");
  ASSERT_EQ(j["labels"].size(), 3u) << j.dump();
  EXPECT_EQ(j["labels"][0]["value"], 1);
  EXPECT_EQ(j["labels"][0]["name"], "Liver");
  EXPECT_EQ(j["labels"][1]["name"], "Spleen");
  EXPECT_EQ(j["labels"][2]["name"], "Tumour");
  EXPECT_NEAR(j["labels"][0]["color"][0].get<double>(), 1.0, 0.005);
  EXPECT_NEAR(j["labels"][0]["color"][1].get<double>(), 0.0, 0.005);
  EXPECT_NEAR(j["labels"][1]["color"][1].get<double>(), 1.0, 0.005);
  const glm::vec4 fallback = LabelTable::defaultColor(3);
  EXPECT_NEAR(j["labels"][2]["color"][0].get<double>(), fallback.r, 1e-6) << "no CIELab: the default colour";
  // The header alone lists the segments, terminology included.
  const nlohmann::json header = describeVolumeFile(p, {}, false);
  ASSERT_EQ(header["segments"].size(), 3u);
  EXPECT_EQ(header["segments"][0]["terminology"], "SCT^10200004^Liver");
  EXPECT_EQ(header["segments"][2]["terminology"], "SCT^108369006^Neoplasm");
  EXPECT_EQ(header["dimensions"], j["dimensions"]);

  const VolumeSequence seq = loadVolumeFile(p);
  ASSERT_EQ(seq.size(), 1u);
  const Volume& v = *seq.step(0);
  ASSERT_TRUE(v.isLabelMap());
  EXPECT_EQ(v.labels()->find(2)->name, "Spleen");
  EXPECT_EQ(v.labels()->find(2)->terminology, "SCT^78961009^Spleen");
  // Every voxel: slice 0 (z 10) liver in the top-left 2 x 2 and tumour at
  // (3, 2); slice 1 spleen on the right half; slice 2 (z 14) background;
  // slice 3 tumour on the last row.
  for (int k = 0; k < 4; ++k)
    for (int jj = 0; jj < 3; ++jj)
      for (int i = 0; i < 4; ++i) {
        int want = 0;
        if (k == 0) want = (i < 2 && jj < 2) ? 1 : (i == 3 && jj == 2) ? 3 : 0;
        if (k == 1) want = i >= 2 ? 2 : 0;
        if (k == 3) want = jj == 2 ? 3 : 0;
        ASSERT_EQ(v.valueAt(i, jj, k), want) << i << "," << jj << "," << k;
      }
  // Voxel centres where the frames' positions put them (pixel spacing
  // "0.75\0.5": 0.5 mm along a row, 0.75 mm down a column).
  const glm::dvec3 c = centre(v, 3, 2, 3);
  EXPECT_NEAR(c.x, 1.5, 1e-4);
  EXPECT_NEAR(c.y, 1.5, 1e-4);
  EXPECT_NEAR(c.z, 16.0, 1e-4);
  EXPECT_NEAR(centre(v, 0, 0, 0).z, 10.0, 1e-4);
}

TEST_F(DicomSegFile, FractionalFramesKeepPixelsOfAtLeastHalfTheMaximum) {
  TestSeg m;
  m.fractional = true;
  m.maxFractional = 255;
  m.segments = {TestSegment{1, "Lesion", kRed, "", "", ""}, TestSegment{2, "Edema", kGreen, "", "", ""}};
  m.frames = {TestSegFrame{1, {0, 0, 0}, std::nullopt, mask([](int i, int) { return i == 0; }, 128)},
              TestSegFrame{2, {0, 0, 0}, std::nullopt, mask([](int i, int) { return i == 1; }, 127)},
              TestSegFrame{2, {0, 0, 3}, std::nullopt, mask([](int i, int) { return i == 2; }, 255)}};
  const fs::path p = save(m);
  const nlohmann::json j = describeVolumeFile(p);
  EXPECT_EQ(j["segmentation"], "FRACTIONAL");
  EXPECT_EQ(j["dimensions"], nlohmann::json({4, 3, 2}));
  EXPECT_EQ(j["spacing"][2], 3.0);
  const VolumeSequence seq = loadVolumeFile(p);
  const Volume& v = *seq.step(0);
  EXPECT_EQ(v.valueAt(0, 1, 0), 1) << "128 of 255: at least half";
  EXPECT_EQ(v.valueAt(1, 1, 0), 0) << "127 of 255: less than half";
  EXPECT_EQ(v.valueAt(2, 0, 1), 2);
  EXPECT_EQ(v.distinctValues(), (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST_F(DicomSegFile, CompressedFractionalFramesAndSegmentNumbersPast255) {
  TestSeg m;
  m.fractional = true;
  m.rle = true;
  m.maxFractional = 100;
  m.segments = {TestSegment{300, "Vessel", kRed, "", "", ""}, TestSegment{7, "Bone", kWhite, "", "", ""}};
  m.frames = {TestSegFrame{300, {0, 0, 0}, std::nullopt, mask([](int i, int j) { return i == j; }, 50)},
              TestSegFrame{7, {0, 0, 1.5}, std::nullopt, mask([](int i, int) { return i == 3; }, 49)},
              TestSegFrame{7, {0, 0, 1.5}, std::nullopt, mask([](int i, int) { return i == 0; }, 100)}};
  const fs::path p = save(m);
  const nlohmann::json j = describeVolumeFile(p);
  EXPECT_EQ(j["voxel_type"], "uint16") << "segment 300 does not fit uint8";
  EXPECT_EQ(j["dimensions"], nlohmann::json({4, 3, 2}));
  const VolumeSequence seq = loadVolumeFile(p);
  const Volume& v = *seq.step(0);
  EXPECT_EQ(v.valueAt(2, 2, 0), 300) << "50 of 100: half";
  EXPECT_EQ(v.valueAt(3, 0, 1), 0) << "49 of 100: less than half";
  EXPECT_EQ(v.valueAt(0, 1, 1), 7);
  EXPECT_EQ(v.labels()->find(300)->name, "Vessel");
}

TEST_F(DicomSegFile, SpacingBetweenSlicesSetsTheGridAndGapsAreBackground) {
  TestSeg m = threeSegments();
  m.spacingBetweenSlices = "1";  // the source CT's: frames 2 mm apart leave empty slices between
  const fs::path p = save(m);
  const nlohmann::json j = describeVolumeFile(p, {}, false);
  EXPECT_EQ(j["dimensions"], nlohmann::json({4, 3, 7})) << "z 10..16 in 1 mm";
  const VolumeSequence seq = loadVolumeFile(p);
  const Volume& v = *seq.step(0);
  EXPECT_EQ(v.valueAt(0, 0, 0), 1);
  EXPECT_EQ(v.valueAt(3, 0, 2), 2);
  EXPECT_EQ(v.valueAt(3, 0, 1), 0);
  EXPECT_EQ(v.valueAt(0, 2, 6), 3);
}

TEST_F(DicomSegFile, OverlappingSegmentsAreKeptBothInLayersAndInfoNamesTheOverlap) {
  TestSeg m = threeSegments();
  m.frames.push_back(TestSegFrame{2, {0, 0, 10}, std::nullopt, mask([](int i, int j) { return i == 1 && j == 1; })});
  const fs::path p = save(m, "overlap.dcm");
  const nlohmann::json j = describeVolumeFile(p, {}, false);
  EXPECT_EQ(j["overlap"], "segment 1 (\"Liver\") and segment 2 (\"Spleen\") overlap at voxel 1, 1, 0 (frame 5)")
      << j.dump();
  const VolumeSequence seq = loadVolumeFile(p);
  const Volume& v = *seq.step(0);
  ASSERT_EQ(v.channels(), 2);
  EXPECT_EQ(v.valueAt(1, 1, 0, 0), 1);  // the liver, and ...
  EXPECT_EQ(v.valueAt(1, 1, 0, 1), 2);  // ... the spleen over it, neither dropped
  EXPECT_EQ(v.labels()->find(2, 1)->name, "Spleen");
  // More layers than a label map holds are refused, listing them.
  std::vector<Label> many;
  for (int l = 0; l < 9; ++l) {
    Label s;
    s.value = static_cast<std::uint32_t>(l + 1);
    s.name = "s" + std::to_string(l + 1);
    s.layer = l;
    many.push_back(s);
  }
  try {
    checkLayerCount(p, many, 9);
    ADD_FAILURE() << "9 layers";
  } catch (const std::exception& x) {
    EXPECT_NE(std::string(x.what()).find("at most 8 layers at once"), std::string::npos) << x.what();
    EXPECT_NE(std::string(x.what()).find("layer 8: 9 s9"), std::string::npos) << x.what();
  }
}

// Liver (1) and tumour (2) overlap on slice 0 (column 1); spleen (3) meets
// neither: first fit puts 1 and 3 in layer 0 and 2 in layer 1.
TestSeg overlappingTumour() {
  TestSeg m;
  m.segments = {TestSegment{1, "liver", kRed, "", "", ""}, TestSegment{2, "tumour", kGreen, "", "", ""},
                TestSegment{3, "spleen", kWhite, "", "", ""}};
  m.frames = {TestSegFrame{1, {0, 0, 0}, std::nullopt, mask([](int i, int) { return i < 2; })},
              TestSegFrame{2, {0, 0, 0}, std::nullopt, mask([](int i, int) { return i == 1; })},
              TestSegFrame{2, {0, 0, 1}, std::nullopt, mask([](int i, int) { return i == 3; })},
              TestSegFrame{3, {0, 0, 0}, std::nullopt, mask([](int i, int j) { return i == 3 && j == 0; })},
              TestSegFrame{3, {0, 0, 1}, std::nullopt, mask([](int i, int) { return i == 0; })}};
  return m;
}

TEST_F(DicomSegFile, OverlappingSegmentsAreGroupedIntoLayersAndReadAtOnceWithoutAChoice) {
  const fs::path p = save(overlappingTumour(), "layers.dcm");
  const VolumeSequence seq = loadVolumeFile(p);
  const Volume& v = *seq.step(0);
  ASSERT_TRUE(v.isLabelMap());
  EXPECT_EQ(v.channels(), 2);
  ASSERT_EQ(v.labels()->size(), 3u);
  EXPECT_EQ(v.labels()->find(1, 0)->name, "liver");
  EXPECT_EQ(v.labels()->find(3, 0)->name, "spleen");
  EXPECT_EQ(v.labels()->find(2, 1)->name, "tumour");
  EXPECT_EQ(v.labels()->find(2, 0), nullptr);
  // Layer 0 as when it is chosen alone, layer 1 the tumour, both at voxel (1, j, 0).
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) {
        int want0 = 0;
        if (k == 0) want0 = i < 2 ? 1 : (i == 3 && j == 0) ? 3 : 0;
        if (k == 1) want0 = i == 0 ? 3 : 0;
        const int want1 = (k == 0 && i == 1) || (k == 1 && i == 3) ? 2 : 0;
        ASSERT_EQ(v.valueAt(i, j, k, 0), want0) << "layer 0 at " << i << "," << j << "," << k;
        ASSERT_EQ(v.valueAt(i, j, k, 1), want1) << "layer 1 at " << i << "," << j << "," << k;
      }
  // `voxflow info` says so, with the overlap that made the second layer.
  const nlohmann::json j = describeVolumeFile(p, {}, false);
  EXPECT_EQ(j["layer"], "layers") << j.dump();
  EXPECT_EQ(j["channels"], 2);
  EXPECT_EQ(j["overlap"], "segment 1 (\"liver\") and segment 2 (\"tumour\") overlap at voxel 1, 0, 0 (frame 2)");
  VolumeReadOptions third;
  third.series = "2";
  try {
    loadVolumeFile(p, third);
    ADD_FAILURE() << "layer 2 of 2";
  } catch (const std::exception& x) {
    EXPECT_NE(std::string(x.what()).find("layers.dcm: layer '2' is not one of the 2 layers"), std::string::npos)
        << x.what();
    EXPECT_NE(std::string(x.what()).find("layer 0: 1 liver, 3 spleen; layer 1: 2 tumour"), std::string::npos)
        << x.what();
  }
}

TEST_F(DicomSegFile, EachLayerReadsAsALabelMapOfItsSegments) {
  const fs::path p = save(overlappingTumour(), "layers.dcm");
  VolumeReadOptions options;
  options.series = "0";
  {
    const VolumeSequence seq = loadVolumeFile(p, options);
    const Volume& v = *seq.step(0);
    ASSERT_TRUE(v.isLabelMap());
    EXPECT_EQ(v.dimensions(), glm::ivec3(4, 3, 2));
    ASSERT_EQ(v.labels()->size(), 2u);
    EXPECT_EQ(v.labels()->find(1)->name, "liver");
    EXPECT_EQ(v.labels()->find(1)->layer, 0);
    EXPECT_EQ(v.labels()->find(3)->name, "spleen");
    EXPECT_EQ(v.labels()->find(3)->layer, 0);
    EXPECT_EQ(v.labels()->find(2), nullptr);
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
          int want = 0;
          if (k == 0) want = i < 2 ? 1 : (i == 3 && j == 0) ? 3 : 0;
          if (k == 1) want = i == 0 ? 3 : 0;
          ASSERT_EQ(v.valueAt(i, j, k), want) << "layer 0 at " << i << "," << j << "," << k;
        }
  }
  options.series = "1";
  {
    const VolumeSequence seq = loadVolumeFile(p, options);
    const Volume& v = *seq.step(0);
    ASSERT_TRUE(v.isLabelMap());
    ASSERT_EQ(v.labels()->size(), 1u);
    EXPECT_EQ(v.labels()->find(2)->name, "tumour");
    EXPECT_EQ(v.labels()->find(2)->layer, 0);  // the one layer of the map read
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
          const int want = (k == 0 && i == 1) || (k == 1 && i == 3) ? 2 : 0;
          ASSERT_EQ(v.valueAt(i, j, k), want) << "layer 1 at " << i << "," << j << "," << k;
        }
  }
  // `voxflow info --series 1`: the layers, each segment's, and the labels read.
  const nlohmann::json j = describeVolumeFile(p, options);
  EXPECT_EQ(j["layers"], 2) << j.dump();
  EXPECT_EQ(j["layer"], "layer 1");
  ASSERT_EQ(j["segments"].size(), 3u);
  EXPECT_EQ(j["segments"][0]["layer"], 0);
  EXPECT_EQ(j["segments"][1]["layer"], 1);
  EXPECT_EQ(j["segments"][2]["layer"], 0);
  ASSERT_EQ(j["labels"].size(), 1u) << j.dump();
  EXPECT_EQ(j["labels"][0]["name"], "tumour");
}

TEST_F(DicomSegFile, ASegOfOneLayerSaysSoAndRefusesOtherLayers) {
  const fs::path p = save(threeSegments());
  const nlohmann::json j = describeVolumeFile(p, {}, false);
  EXPECT_EQ(j["layers"], 1);
  EXPECT_EQ(j["layer"], "single");
  VolumeReadOptions options;
  options.series = "0";
  EXPECT_EQ(loadVolumeFile(p, options).step(0)->labels()->size(), 3u);
  options.series = "1";
  EXPECT_NE(errorOf(p, options).find("layer '1' is not one of the 1 layer"), std::string::npos) << errorOf(p, options);
}

TEST_F(DicomSegFile, FractionalSegmentsOverlapWhereBothAreNonZero) {
  TestSeg m;
  m.fractional = true;
  m.maxFractional = 255;
  m.segments = {TestSegment{1, "Lesion", kRed, "", "", ""}, TestSegment{2, "Edema", kGreen, "", "", ""}};
  // Pixel column 0: lesion 200, edema 10 (below half, yet non-zero: an overlap).
  m.frames = {TestSegFrame{1, {0, 0, 0}, std::nullopt, mask([](int i, int) { return i == 0; }, 200)},
              TestSegFrame{2, {0, 0, 0}, std::nullopt, mask([](int i, int) { return i == 0; }, 10)},
              TestSegFrame{2, {0, 0, 0}, std::nullopt, mask([](int i, int) { return i == 2; }, 255)}};
  const fs::path p = save(m, "fractional.dcm");
  {
    // Layer 0: the lesion; layer 1: the edema, where it is at least half.
    const VolumeSequence both = loadVolumeFile(p);
    ASSERT_EQ(both.step(0)->channels(), 2);
    EXPECT_EQ(both.step(0)->labels()->find(2, 1)->name, "Edema");
    EXPECT_EQ(both.step(0)->valueAt(0, 0, 0, 0), 1);
    EXPECT_EQ(both.step(0)->valueAt(0, 0, 0, 1), 0) << "10 of 255 is below half";
    EXPECT_EQ(both.step(0)->valueAt(2, 0, 0, 1), 2);
  }
  VolumeReadOptions options;
  options.series = "1";
  const VolumeSequence seq = loadVolumeFile(p, options);
  const Volume& v = *seq.step(0);
  EXPECT_EQ(v.valueAt(0, 0, 0), 0) << "10 of 255 is below half";
  EXPECT_EQ(v.valueAt(2, 0, 0), 2);
  options.series = "0";
  EXPECT_EQ(loadVolumeFile(p, options).step(0)->valueAt(0, 1, 0), 1);
}

TEST_F(DicomSegFile, ThreeSegmentsOnOneVoxelMakeThreeLayers) {
  TestSeg m;
  m.segments = {TestSegment{1, "a", kRed, "", "", ""}, TestSegment{2, "b", kGreen, "", "", ""},
                TestSegment{3, "c", kWhite, "", "", ""}};
  for (unsigned s = 1; s <= 3; ++s)
    m.frames.push_back(TestSegFrame{s, {0, 0, 0}, std::nullopt, mask([](int i, int j) { return i == 0 && j == 0; })});
  const fs::path p = save(m, "three.dcm");
  const VolumeSequence seq = loadVolumeFile(p);
  const Volume& v = *seq.step(0);
  ASSERT_EQ(v.channels(), 3);
  for (int layer = 0; layer < 3; ++layer) {
    EXPECT_EQ(v.valueAt(0, 0, 0, layer), layer + 1) << "layer " << layer;
    EXPECT_EQ(v.labels()->find(static_cast<std::uint32_t>(layer + 1), layer)->name, std::string(1, 'a' + layer));
  }
  VolumeReadOptions options;
  options.series = "3";
  EXPECT_NE(errorOf(p, options).find("layer 0: 1 a; layer 1: 2 b; layer 2: 3 c"), std::string::npos)
      << errorOf(p, options);
}

TEST(SegmentLayers, FirstFitInTheOrderGiven) {
  // 0-1 and 1-2 overlap: 0 and 2 share layer 0; 3 overlaps 0 and 1: layer 2.
  const auto overlap = [](std::size_t i, std::size_t j) {
    const std::pair<std::size_t, std::size_t> p{i, j};
    return p == std::pair<std::size_t, std::size_t>{1, 0} || p == std::pair<std::size_t, std::size_t>{2, 1} ||
           p == std::pair<std::size_t, std::size_t>{3, 0} || p == std::pair<std::size_t, std::size_t>{3, 1};
  };
  EXPECT_EQ(firstFitLayers(4, overlap), (std::vector<int>{0, 1, 0, 2}));
  EXPECT_TRUE(firstFitLayers(0, overlap).empty());
  std::vector<Label> labels(3);
  labels[0].value = 1, labels[0].name = "liver", labels[0].layer = 0;
  labels[1].value = 2, labels[1].name = "tumour", labels[1].layer = 1;
  labels[2].value = 3, labels[2].name = "spleen", labels[2].layer = 0;
  EXPECT_EQ(segmentLayerList(labels, 3), "layer 0: 1 liver, 3 spleen; layer 1: 2 tumour; layer 2: no segments");
  EXPECT_EQ(chooseSegmentLayer("x.dcm", "", labels, 2), -1);
  EXPECT_EQ(chooseSegmentLayer("x.dcm", "1", labels, 2), 1);
  EXPECT_THROW(chooseSegmentLayer("x.dcm", "one", labels, 2), std::runtime_error);
  EXPECT_EQ(labelsOfLayer(labels, 0).size(), 2u);
  EXPECT_EQ(labelsOfLayer(labels, -1).size(), 3u);
}

TEST_F(DicomSegFile, FramesOffTheGridAreRefusedNamingTheFrame) {
  {
    TestSeg m = threeSegments();
    m.spacingBetweenSlices = "2";
    m.frames[2].position = {0, 0, 15};  // between the slices 14 and 16
    const std::string e = errorOf(save(m, "between.dcm"));
    EXPECT_NE(e.find("between.dcm"), std::string::npos) << e;
    EXPECT_NE(e.find("frame 3 lies 1 mm off the grid of slices 2 mm apart from frame 2"), std::string::npos) << e;
  }
  {
    TestSeg m = threeSegments();
    m.frames[0].position = {0.3, 0, 12};  // shifted along a row
    const std::string e = errorOf(save(m, "shifted.dcm"));
    EXPECT_NE(e.find("shifted.dcm"), std::string::npos) << e;
    EXPECT_NE(e.find("frame 1 is shifted 0.3 mm in its plane from frame 2"), std::string::npos) << e;
  }
}

TEST_F(DicomSegFile, MixedOrientationsAndUnlistedSegmentsAreRefused) {
  {
    TestSeg m = threeSegments();
    m.frames[1].orientation = "0\\1\\0\\1\\0\\0";
    const std::string e = errorOf(save(m, "mixed.dcm"));
    EXPECT_NE(e.find("mixed.dcm: frame 2 is not oriented as frame 1"), std::string::npos) << e;
  }
  {
    TestSeg m = threeSegments();
    m.frames[3].segment = 7;
    const std::string e = errorOf(save(m, "unlisted.dcm"));
    EXPECT_NE(e.find("unlisted.dcm: frame 4 belongs to segment 7, which the Segment Sequence does not list"),
              std::string::npos)
        << e;
  }
}

}  // namespace
}  // namespace voxflow
