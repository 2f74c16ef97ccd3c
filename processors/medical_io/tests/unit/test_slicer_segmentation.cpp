// 3D Slicer segmentations (.seg.nrrd): segments into a label table, layers
// merged when they do not overlap, chosen when they do, and refused
// without a choice, never dropped.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "medical_io/nrrd/slicer_segmentation.h"
#include "medical_io/tests/unit/read_with_module.h"
#include "medical_io/tests/unit/test_file_bytes.h"
#include "temp_dir_test.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;
using test::gzipStored;

std::string segment(int n, const std::string& name, int value, int layer, const std::string& color,
                    const std::string& tags = "") {
  const std::string p = "Segment" + std::to_string(n) + "_";
  return p + "ID:=Segment_" + std::to_string(n + 1) + "\n" + p + "Name:=" + name + "\n" + p + "Color:=" + color +
         "\n" + p + "LabelValue:=" + std::to_string(value) + "\n" + p + "Layer:=" + std::to_string(layer) + "\n" + p +
         "Extent:=0 3 0 2 0 1\n" + p + "Tags:=" + tags + "\n";
}

const std::string kLiverTags =
    "Segmentation.Status:inprogress|TerminologyEntry:Segmentation category and type - 3D Slicer General Anatomy "
    "list~SCT^123037004^Anatomical Structure~SCT^10200004^Liver~^^~Anatomic codes - DICOM master list~^^~^^|";

class SegFiles : public test::TempDirTest {
 protected:
  // A 4x3x2 segmentation with `layers` layers (a 4D file when more than 1).
  fs::path seg(const std::string& name, int layers, const std::string& segments, const std::string& voxels) {
    const std::string dims = layers > 1 ? "dimension: 4\nsizes: " + std::to_string(layers) + " 4 3 2\n"
                                        : "dimension: 3\nsizes: 4 3 2\n";
    const std::string dirs = layers > 1 ? "space directions: none (-1,0,0) (0,-1,0) (0,0,2.5)\nkinds: list domain domain domain\n"
                                        : "space directions: (-1,0,0) (0,-1,0) (0,0,2.5)\nkinds: domain domain domain\n";
    return write(name, "NRRD0004\ntype: unsigned char\n" + dims + "space: right-anterior-superior\n" + dirs +
                           "encoding: gzip\nspace origin: (5,6,7)\n" + segments +
                           "Segmentation_MasterRepresentation:=Binary labelmap\n\n" + gzipStored(voxels));
  }
  std::string errorOf(const fs::path& path, const VolumeReadOptions& options = {}) {
    try {
      loadVolumeFile(path, options);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << path << " was read";
    return {};
  }
};

TEST_F(SegFiles, ThreeSegmentsBecomeALabelMapWithTheirTable) {
  std::string voxels(24, '\0');
  voxels[0] = 1, voxels[5] = 2, voxels[23] = 3;
  const auto path = seg("three.seg.nrrd", 1,
                        segment(0, "liver", 1, 0, "0.866667 0.509804 0.396078", kLiverTags) +
                            segment(1, "vessels", 2, 0, "0 0.592157 0.807843") + segment(2, "tumour", 3, 0, "1 1 0"),
                        voxels);
  const auto vHeld = loadVolumeFile(path).step(0);
  const Volume& v = *vHeld;
  ASSERT_TRUE(v.isLabelMap());
  EXPECT_EQ(v.dimensions(), glm::ivec3(4, 3, 2));
  const LabelTable& t = *v.labels();
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.find(1)->name, "liver");
  EXPECT_EQ(t.find(1)->terminology, "SCT^10200004^Liver");
  EXPECT_NEAR(t.find(2)->color.g, 0.592157f, 1e-6);
  EXPECT_EQ(t.find(3)->color, glm::vec4(1, 1, 0, 1));
  EXPECT_EQ(t.find(3)->layer, 0);
  EXPECT_EQ(v.valueAt(1, 1, 0), 2);  // voxel 5
  const auto j = describeVolumeFile(path);
  EXPECT_EQ(j["segmentation"], "3D Slicer");
  ASSERT_EQ(j["segments"].size(), 3u);
  EXPECT_EQ(j["segments"][0]["extent"], nlohmann::json({0, 3, 0, 2, 0, 1}));
  ASSERT_EQ(j["labels"].size(), 3u);
  EXPECT_EQ(j["labels"][2]["name"], "tumour");
  EXPECT_EQ(j["coordinates"], "LPS");
  // RAS (-1, 0, 0) per i is LPS (1, 0, 0): the corner half a voxel before voxel 0 at LPS (-5, -6, 7).
  EXPECT_NEAR(j["model_to_world"][0][0].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(j["model_to_world"][0][3].get<double>(), -5.5, 1e-9);
}

TEST_F(SegFiles, OverlappingLayersAreReadAsLayersOrOneIsChosen) {
  // Layer 0: liver (1) at voxels 0..3; layer 1: tumour (1) at voxels 2..5, overlapping the liver.
  std::string voxels(2 * 24, '\0');
  for (int i = 0; i < 4; ++i) voxels[2 * i] = 1;
  for (int i = 2; i < 6; ++i) voxels[2 * i + 1] = 1;
  const auto path =
      seg("overlap.seg.nrrd", 2, segment(0, "liver", 1, 0, "1 0 0") + segment(1, "tumour", 1, 1, "0 1 0"), voxels);
  {
    // Both layers at once: one channel each, the same value 1 naming the
    // liver in layer 0 and the tumour in layer 1.
    const auto vHeld = loadVolumeFile(path).step(0);
    const Volume& v = *vHeld;
    ASSERT_TRUE(v.isLabelMap());
    EXPECT_EQ(v.channels(), 2);
    ASSERT_EQ(v.labels()->size(), 2u);
    EXPECT_EQ(v.labels()->find(1, 0)->name, "liver");
    EXPECT_EQ(v.labels()->find(1, 1)->name, "tumour");
    for (int i = 0; i < 24; ++i) {
      EXPECT_EQ(v.valueAt(i % 4, i / 4 % 3, i / 12, 0), i < 4 ? 1 : 0) << "liver at voxel " << i;
      EXPECT_EQ(v.valueAt(i % 4, i / 4 % 3, i / 12, 1), i >= 2 && i < 6 ? 1 : 0) << "tumour at voxel " << i;
    }
    const nlohmann::json j = describeVolumeFile(path);
    EXPECT_EQ(j["layer"], "layers");
    EXPECT_EQ(j["channels"], 2);
    ASSERT_EQ(j["labels"].size(), 2u) << j.dump();
    EXPECT_EQ(j["labels"][1]["name"], "tumour");
    EXPECT_EQ(j["labels"][1]["layer"], 1);
  }
  VolumeReadOptions second;
  second.series = "1";
  const auto vHeld = loadVolumeFile(path, second).step(0);
  const Volume& v = *vHeld;
  ASSERT_TRUE(v.isLabelMap());
  EXPECT_EQ(v.channels(), 1);
  EXPECT_EQ(v.labels()->size(), 1u);
  EXPECT_EQ(v.labels()->find(1)->name, "tumour");
  EXPECT_EQ(v.labels()->find(1)->layer, 0);  // the one layer of the map read
  EXPECT_EQ(v.valueAt(0, 0, 0), 0);
  EXPECT_EQ(v.valueAt(2, 0, 0), 1);
  EXPECT_EQ(v.valueAt(1, 1, 0), 1);  // voxel 5
  EXPECT_EQ(describeVolumeFile(path, second)["layer"], "layer 1");
  second.series = "2";
  EXPECT_NE(errorOf(path, second).find("layer '2' is not one of the 2 layers"), std::string::npos);

  // Distinct values that overlap in space: read as layers too.
  const auto distinct =
      seg("overlap2.seg.nrrd", 2, segment(0, "liver", 1, 0, "1 0 0") + segment(1, "tumour", 2, 1, "0 1 0"),
          [&] {
            std::string w = voxels;
            for (int i = 2; i < 6; ++i) w[2 * i + 1] = 2;
            return w;
          }());
  const auto both = loadVolumeFile(distinct).step(0);
  EXPECT_EQ(both->channels(), 2);
  EXPECT_EQ(both->valueAt(2, 0, 0, 0), 1);
  EXPECT_EQ(both->valueAt(2, 0, 0, 1), 2);
  EXPECT_EQ(both->labels()->find(2, 1)->name, "tumour");
  EXPECT_EQ(both->labels()->find(2, 0), nullptr);
}

TEST_F(SegFiles, LayersThatDoNotOverlapAreMerged) {
  std::string voxels(2 * 24, '\0');
  voxels[0] = 1;       // voxel 0, layer 0: liver
  voxels[2 * 7 + 1] = 2;  // voxel 7, layer 1: tumour
  const auto path =
      seg("apart.seg.nrrd", 2, segment(0, "liver", 1, 0, "1 0 0") + segment(1, "tumour", 2, 1, "0 1 0"), voxels);
  const auto vHeld = loadVolumeFile(path).step(0);
  const Volume& v = *vHeld;
  EXPECT_EQ(v.valueAt(0, 0, 0), 1);
  EXPECT_EQ(v.valueAt(3, 1, 0), 2);
  ASSERT_EQ(v.labels()->size(), 2u);
  EXPECT_EQ(v.labels()->find(2)->layer, 0);  // merged: one layer
  EXPECT_EQ(v.channels(), 1);
  EXPECT_EQ(describeVolumeFile(path)["layer"], "merged");
}

TEST_F(SegFiles, OldFilesWithoutLabelValuesHaveOneLayerPerSegment) {
  std::string voxels(2 * 24, '\0');
  voxels[0] = 1;
  voxels[2 * 3 + 1] = 1;
  const auto path = write("old.seg.nrrd",
                          "NRRD0004\ntype: uint8\ndimension: 4\nsizes: 2 4 3 2\nspace: LPS\nspace directions: none "
                          "(1,0,0) (0,1,0) (0,0,1)\nkinds: list domain domain domain\nencoding: raw\n"
                          "Segment0_Name:=a\nSegment0_Color:=1 0 0\nSegment1_Name:=b\nSegment1_Color:=0 0 1\n\n" +
                              voxels);
  // Both are value 1, one per layer: no merge; both layers, or one chosen.
  const auto both = loadVolumeFile(path).step(0);
  ASSERT_EQ(both->channels(), 2);
  EXPECT_EQ(both->labels()->find(1, 0)->name, "a");
  EXPECT_EQ(both->labels()->find(1, 1)->name, "b");
  EXPECT_EQ(both->valueAt(0, 0, 0, 0), 1);
  EXPECT_EQ(both->valueAt(3, 0, 0, 1), 1);
  VolumeReadOptions b;
  b.series = "1";
  const auto vHeld = loadVolumeFile(path, b).step(0);
  const Volume& v = *vHeld;
  EXPECT_EQ(v.labels()->find(1)->name, "b");
  EXPECT_EQ(v.valueAt(3, 0, 0), 1);
}

TEST_F(SegFiles, BrokenSegmentFieldsAreErrors) {
  const std::string voxels(24, '\0');
  const auto zero = seg("zero.seg.nrrd", 1, segment(0, "x", 0, 0, "1 0 0"), voxels);
  EXPECT_NE(errorOf(zero).find("Segment0_LabelValue is 0"), std::string::npos);
  const auto layer = seg("layer.seg.nrrd", 1, segment(0, "x", 1, 3, "1 0 0"), voxels);
  EXPECT_NE(errorOf(layer).find("Segment0_Layer is 3 ('x') but the file holds 1 layer"), std::string::npos);
  const auto same = seg("same.seg.nrrd", 1, segment(0, "x", 4, 0, "1 0 0") + segment(1, "y", 4, 0, "1 0 0"), voxels);
  EXPECT_NE(errorOf(same).find("the same label value 4 in layer 0"), std::string::npos);
  const auto colour = seg("colour.seg.nrrd", 1, segment(0, "x", 1, 0, "255 0 0"), voxels);
  EXPECT_NE(errorOf(colour).find("Segment0_Color is '255 0 0'"), std::string::npos);
  const auto big = seg("big.seg.nrrd", 1, segment(0, "x", 300, 0, "1 0 0"), voxels);
  EXPECT_NE(errorOf(big).find("do not fit its voxels"), std::string::npos);
}

TEST(SlicerTerminology, TheTypeCodeOfTheEntry) {
  EXPECT_EQ(terminologyTypeOf(kLiverTags), "SCT^10200004^Liver");
  EXPECT_EQ(terminologyTypeOf("Segmentation.Status:done|"), "");
  EXPECT_EQ(terminologyTypeOf("TerminologyEntry:ctx~SCT^1^Cat~^^~^^~x~^^~^^|"), "");
}

}  // namespace
}  // namespace voxflow
