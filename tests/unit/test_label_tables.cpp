// Label-table files: Slicer .ctbl and .csv, ITK-SNAP label descriptions and
// FreeSurfer LUTs into LabelTable, told apart by name and content, with
// errors that say file:line.
#include <string>

#include <gtest/gtest.h>

#include "voxflow/io/label_tables/label_map_table.h"
#include "voxflow/io/label_tables/label_table_file.h"
#include "temp_dir_test.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;

class LabelTableFiles : public test::TempDirTest {
 protected:
  std::string errorOf(const fs::path& path) {
    try {
      readLabelTableFile(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << path << " was read";
    return {};
  }
};

TEST_F(LabelTableFiles, SlicerColorTable) {
  const auto path = write("organs.ctbl", "# Color table file organs.ctbl\n# 3 values\n0 Background 0 0 0 0\n"
                                         "1 liver 221 130 101 255\r\n7 spleen 157 108 162 128\n");
  EXPECT_EQ(labelTableFormatOf(path, ""), LabelTableFormat::SlicerColorTable);
  const LabelTable t = readLabelTableFile(path);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.find(1)->name, "liver");
  EXPECT_EQ(t.find(1)->color, glm::vec4(221 / 255.0f, 130 / 255.0f, 101 / 255.0f, 1.0f));
  EXPECT_FLOAT_EQ(t.find(7)->color.a, 128 / 255.0f);
  EXPECT_EQ(t.find(0)->color.a, 0.0f);
}

TEST_F(LabelTableFiles, SlicerCsvWithQuotesAndExtraColumns) {
  const auto path = write("organs.csv", "LabelValue,Name,Color_R,Color_G,Color_B,Color_A,Category\n"
                                        "1,\"liver, left lobe\",221,130,101,255,SCT^123037004^Anatomical Structure\n"
                                        "2,kidney,185,102,83,255,\n");
  const LabelTable t = readLabelTableFile(path);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.find(1)->name, "liver, left lobe");
  EXPECT_FLOAT_EQ(t.find(2)->color.r, 185 / 255.0f);
  const auto bad = write("bad.csv", "LabelValue,Name,Color_R,Color_G,Color_B\n1,a,1,2,3\n");
  EXPECT_NE(errorOf(bad).find("bad.csv:1: the header row has no 'Color_A' column"), std::string::npos);
}

TEST_F(LabelTableFiles, ItkSnapLabelDescription) {
  const auto path = write("labels.txt", "################################################\n"
                                        "# ITK-SnAP Label Description File\n"
                                        "    0     0    0    0        0  0  0    \"Clear Label\"\n"
                                        "    1   255    0    0        1  1  1    \"Left hippocampus\"\n"
                                        "    2     0  255    0      0.5  0  1    \"Right hippocampus\"\n");
  EXPECT_EQ(labelTableFormatOf(path, std::string("# ITK-SnAP Label Description File\n")), LabelTableFormat::ItkSnap);
  const LabelTable t = readLabelTableFile(path);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.find(1)->name, "Left hippocampus");
  EXPECT_EQ(t.find(1)->color, glm::vec4(1, 0, 0, 1));
  EXPECT_FLOAT_EQ(t.find(2)->color.a, 0.5f);
  EXPECT_FALSE(t.find(2)->visible);
  EXPECT_TRUE(t.find(1)->visible);
  const auto alpha = write("alpha.txt", "1 255 0 0 255 1 1 \"x\"\n");
  EXPECT_NE(errorOf(alpha).find("alpha.txt:1: A (opacity) is 255; must be in 0"), std::string::npos);
}

TEST_F(LabelTableFiles, FreeSurferLutTransparencyIsTheFourthNumber) {
  const auto path = write("FreeSurferColorLUT.txt", "#$Id: FreeSurferColorLUT.txt\n#No. Label Name: R G B A\n\n"
                                                    "0   Unknown                 0   0   0   0\n"
                                                    "2   Left-Cerebral-White-Matter  245 245 245 0\n"
                                                    "17  Left-Hippocampus        220 216  20 64\n"
                                                    "1000 ctx-lh-unknown 25 5 25 0 1\n");
  EXPECT_EQ(labelTableFormatOf(path, ""), LabelTableFormat::FreeSurferLut);
  const LabelTable t = readLabelTableFile(path);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t.find(2)->name, "Left-Cerebral-White-Matter");
  EXPECT_FLOAT_EQ(t.find(2)->color.a, 1.0f);  // transparency 0: opaque
  EXPECT_FLOAT_EQ(t.find(17)->color.a, 191 / 255.0f);
  EXPECT_EQ(t.find(1000)->name, "ctx-lh-unknown");
}

TEST_F(LabelTableFiles, SixColumnsWithoutAClueAreRefused) {
  const auto path = write("colours.txt", "1 liver 221 130 101 255\n");
  const std::string e = errorOf(path);
  EXPECT_NE(e.find("colours.txt: cannot tell which label table format"), std::string::npos) << e;
  const auto slicer = write("slicer.txt", "# Color table file /tmp/slicer.txt\n1 liver 221 130 101 255\n");
  EXPECT_FLOAT_EQ(readLabelTableFile(slicer).find(1)->color.a, 1.0f);
}

TEST_F(LabelTableFiles, ErrorsSayFileAndLine) {
  const auto twice = write("twice.ctbl", "1 a 1 2 3 255\n# note\n1 b 1 2 3 255\n");
  EXPECT_NE(errorOf(twice).find("twice.ctbl:3: value 1 ('b') is named already on line 1 ('a')"), std::string::npos);
  const auto range = write("range.ctbl", "1 a 1 2 300 255\n");
  EXPECT_NE(errorOf(range).find("range.ctbl:1: blue is 300; must be 0 to 255"), std::string::npos);
  const auto shortLine = write("short.ctbl", "1 a 1 2\n");
  EXPECT_NE(errorOf(shortLine).find("short.ctbl:1: has 4 columns"), std::string::npos);
  const auto text = write("text.ctbl", "one a 1 2 3 4\n");
  EXPECT_NE(errorOf(text).find("the value is 'one', not a whole number"), std::string::npos);
  const auto empty = write("empty.ctbl", "# nothing\n");
  EXPECT_NE(errorOf(empty).find("names no labels"), std::string::npos);
  EXPECT_NE(errorOf(dir_ / "missing.ctbl").find("missing.ctbl"), std::string::npos);
}

TEST(LabelMapTable, NamesWhatFitsAndCoversWhatIsPresent) {
  Label liver;
  liver.value = 1;
  liver.name = "liver";
  Label far;
  far.value = 1000;
  far.name = "far";
  const LabelTable named({liver, far});
  const LabelTable t = labelMapTable({0, 1, 5}, named, VoxelType::UInt8);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.find(1)->name, "liver");
  EXPECT_EQ(t.find(5)->name, "Label 5");
  EXPECT_EQ(t.find(1000), nullptr);  // uint8 cannot hold it
  EXPECT_NE(labelMapTable({}, named, VoxelType::UInt16).find(1000), nullptr);
}

}  // namespace
}  // namespace voxflow
