// NIfTI label maps: intent_code 1002 makes a label map, named by the colour
// table in aux_file when that file lies beside, "Label N" otherwise; wide
// stored types become 16-bit labels only when every value fits, 32-bit
// ones when they fit 32 bits. Files
// written with nifti1.h's header struct.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nifti/nifti1.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "medical_io/tests/unit/test_file_bytes.h"
#include "temp_dir_test.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;
using test::pack;

std::string labelNifti(short datatype, short bitpix, const std::string& aux, const std::string& voxels,
                       short intent = NIFTI_INTENT_LABEL) {
  nifti_1_header h;
  std::memset(&h, 0, sizeof h);
  h.sizeof_hdr = 348;
  h.dim[0] = 3;
  h.dim[1] = 2;
  h.dim[2] = 2;
  h.dim[3] = 1;
  for (int i = 4; i < 8; ++i) h.dim[i] = 1;
  h.datatype = datatype;
  h.bitpix = bitpix;
  for (int i = 0; i < 8; ++i) h.pixdim[i] = 1;
  h.vox_offset = 352;
  h.xyzt_units = NIFTI_UNITS_MM;
  h.intent_code = intent;
  std::strncpy(h.aux_file, aux.c_str(), sizeof h.aux_file - 1);
  std::memcpy(h.magic, "n+1", 4);
  return std::string(reinterpret_cast<const char*>(&h), sizeof h) + std::string(4, '\0') + voxels;
}

class NiftiLabelMaps : public test::TempDirTest {};

TEST_F(NiftiLabelMaps, AuxFileColourTableNamesTheLabels) {
  write("organs.ctbl", "0 background 0 0 0 0\n1 liver 221 130 101 255\n3 kidney 185 102 83 255\n");
  const auto path =
      write("organs.nii", labelNifti(DT_UINT8, 8, "organs.ctbl", pack(std::vector<std::uint8_t>{0, 1, 3, 4})));
  const auto vHeld = loadVolumeFile(path).step(0);
  const Volume& v = *vHeld;
  ASSERT_TRUE(v.isLabelMap());
  EXPECT_EQ(v.labels()->find(1)->name, "liver");
  EXPECT_EQ(v.labels()->find(4)->name, "Label 4");  // present, not in the table
  const auto j = describeVolumeFile(path);
  EXPECT_EQ(j["intent"], "label");
  EXPECT_EQ(j["label_table_format"], "slicer-ctbl");
  ASSERT_EQ(j["labels"].size(), 4u);  // 0 is named by the table, so it is listed
  EXPECT_EQ(j["labels"][0]["name"], "background");
  EXPECT_EQ(j["labels"][2]["name"], "kidney");
  EXPECT_EQ(j["labels"][3]["name"], "Label 4");
}

TEST_F(NiftiLabelMaps, Int32LabelsBecomeUInt16AndWithoutATableAreCovered) {
  const auto path = write("int32.nii", labelNifti(DT_INT32, 32, "not-a-file.lut",
                                                  pack(std::vector<std::int32_t>{0, 2, 1000, 2})));
  const auto vHeld = loadVolumeFile(path).step(0);
  const Volume& v = *vHeld;
  EXPECT_EQ(v.voxelType(), VoxelType::UInt16);
  EXPECT_EQ(v.valueAt(0, 1, 0), 1000);
  ASSERT_TRUE(v.isLabelMap());
  EXPECT_EQ(v.labels()->size(), 2u);
  EXPECT_EQ(v.labels()->find(1000)->name, "Label 1000");
  EXPECT_EQ(describeVolumeFile(path, {}, false)["voxel_type"], "uint16");
}

TEST_F(NiftiLabelMaps, LabelsBeyond16BitsAreUInt32AsStored) {
  const auto path = write("uint32.nii", labelNifti(DT_UINT32, 32, "",
                                                   pack(std::vector<std::uint32_t>{0, 70000, 16777215, 70000})));
  const auto vHeld = loadVolumeFile(path).step(0);
  const Volume& v = *vHeld;
  EXPECT_EQ(v.voxelType(), VoxelType::UInt32);
  EXPECT_EQ(v.valueAt(1, 0, 0), 70000);
  EXPECT_EQ(v.valueAt(0, 1, 0), 16777215);
  ASSERT_TRUE(v.isLabelMap());
  EXPECT_EQ(v.distinctValues(), (std::vector<std::uint32_t>{0, 70000, 16777215}));
  EXPECT_EQ(v.labels()->find(70000)->name, "Label 70000");
  const nlohmann::json j = describeVolumeFile(path);
  EXPECT_EQ(j["voxel_type"], "uint32");
  ASSERT_EQ(j["labels"].size(), 2u) << j.dump();
  EXPECT_EQ(j["labels"][1]["value"], 16777215);
}

// Unscaled integers are read as stored, never through float32, where 2^24 + 1
// would read as 2^24: every 32-bit label is itself, and 64-bit ones too
// while they fit 32 bits. A uint64 beyond is refused with its value.
TEST_F(NiftiLabelMaps, IntegerLabelsOfEveryWidthAreReadExactlyUpTo32Bits) {
  const std::vector<std::uint32_t> values{16777216, 16777217, 4000000001u, 4294967295u};
  const auto u32 = write("u32.nii", labelNifti(DT_UINT32, 32, "", pack(values)));
  const auto i64 = write("i64.nii", labelNifti(DT_INT64, 64, "",
                                               pack(std::vector<std::int64_t>{16777216, 16777217, 4000000001,
                                                                              4294967295})));
  const auto u64 = write("u64.nii", labelNifti(DT_UINT64, 64, "",
                                               pack(std::vector<std::uint64_t>{16777216, 16777217, 4000000001u,
                                                                               4294967295u})));
  for (const auto& path : {u32, i64, u64}) {
    const auto v = loadVolumeFile(path).step(0);
    EXPECT_EQ(v->voxelType(), VoxelType::UInt32) << path;
    EXPECT_EQ(v->distinctValues(), values) << path;
    EXPECT_EQ(v->valueAt(1, 0, 0), 16777217) << path;
    EXPECT_EQ(v->labels()->find(4000000001u)->name, "Label 4000000001") << path;
    EXPECT_EQ(describeVolumeFile(path, {}, false)["voxel_type"], "uint32") << path;
  }
  // int32 labels that fit 16 bits still become uint16.
  const auto small = write("i32.nii", labelNifti(DT_INT32, 32, "", pack(std::vector<std::int32_t>{0, 7, 65535, 7})));
  EXPECT_EQ(loadVolumeFile(small).step(0)->voxelType(), VoxelType::UInt16);
  const auto past = write("past.nii", labelNifti(DT_UINT64, 64, "",
                                                 pack(std::vector<std::uint64_t>{0, 1, 4294967296u, 2})));
  try {
    loadVolumeFile(past);
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("past.nii: is a label map (intent_code 1002) but its uint64 values run from 0 "
                                         "to 4294967296; labels must be whole numbers from 0 to 4294967295"),
              std::string::npos)
        << e.what();
  }
  // A float label map past 2^24 is still refused: through float32 a label
  // there could have been rounded into its neighbour.
  const auto floats = write("f64.nii", labelNifti(DT_FLOAT64, 64, "",
                                                  pack(std::vector<double>{0, 1, 16777217.0, 2})));
  try {
    loadVolumeFile(floats);
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("beyond 16777215 (2^24 - 1)"), std::string::npos) << e.what();
  }
}

TEST_F(NiftiLabelMaps, LabelsThatAreNotSmallWholeNumbersAreRefused) {
  const auto frac = write("frac.nii", labelNifti(DT_FLOAT32, 32, "", pack(std::vector<float>{0, 1.5f, 2, 3})));
  try {
    loadVolumeFile(frac);
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("frac.nii: is a label map (intent_code 1002) but its float32 values are not "
                                         "all whole numbers"),
              std::string::npos)
        << e.what();
  }
  const auto wide = write("wide.nii", labelNifti(DT_INT32, 32, "", pack(std::vector<std::int32_t>{0, 1, 70000, -1})));
  EXPECT_THROW(loadVolumeFile(wide), std::runtime_error);
  // Not a label intent: the same int32 file is intensities, float32 as before.
  const auto plain = write("plain.nii", labelNifti(DT_INT32, 32, "", pack(std::vector<std::int32_t>{0, 1, 70000, -1}),
                                                   NIFTI_INTENT_NONE));
  const auto vHeld = loadVolumeFile(plain).step(0);
  const Volume& v = *vHeld;
  EXPECT_FALSE(v.isLabelMap());
  EXPECT_EQ(v.voxelType(), VoxelType::Float32);
}

TEST_F(NiftiLabelMaps, ABrokenTableBesideIsAnErrorNotIgnored) {
  write("broken.ctbl", "1 liver red green blue 255\n");
  const auto path = write("b.nii", labelNifti(DT_UINT8, 8, "broken.ctbl", std::string(4, '\1')));
  try {
    loadVolumeFile(path);
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.ctbl:1: red is 'red'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace voxflow
