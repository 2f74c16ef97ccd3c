// Opening volume files by name: dispatch by extension, raw files through a
// voxflow-raw JSON description, describeVolumeFile's fields, and the errors
// for unknown extensions and missing files.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "voxflow/io/volume_file.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;

class VolumeFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("voxflow-test-volfile-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // 3x2x2 int16 little-endian, values -5 .. 6, behind a 4-byte header.
    std::string bytes = "HDR!";
    for (int i = 0; i < 12; ++i) {
      const std::int16_t v = static_cast<std::int16_t>(i - 5);
      bytes.append(reinterpret_cast<const char*>(&v), 2);
    }
    std::ofstream(dir_ / "scan.dat", std::ios::binary) << bytes;
    std::ofstream(dir_ / "scan.dat.json") << R"({"format": "voxflow-raw", "file": "scan.dat",
      "dimensions": [3, 2, 2], "voxel_type": "int16", "spacing": [0.957, 0.957, 1.5], "header_offset": 4})";
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string errorOf(const fs::path& p) {
    try {
      loadVolumeFile(p);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "<no error>";
  }
  fs::path dir_;
};

TEST_F(VolumeFiles, RawThroughItsSidecarOrTheJson) {
  for (const fs::path& p : {dir_ / "scan.dat", dir_ / "scan.dat.json"}) {
    const VolumeSequence seq = loadVolumeFile(p);
    ASSERT_EQ(seq.size(), 1u) << p;
    const auto v = seq.step(0);
    EXPECT_EQ(v->dimensions(), glm::ivec3(3, 2, 2));
    EXPECT_EQ(v->voxelType(), VoxelType::Int16);
    EXPECT_EQ(v->valueAt(0, 0, 0), -5.0);
    EXPECT_EQ(v->valueAt(2, 1, 1), 6.0);
    EXPECT_FLOAT_EQ(v->spacing().z, 1.5f);
  }
}

TEST_F(VolumeFiles, DescribeRawFile) {
  const auto j = describeVolumeFile(dir_ / "scan.dat");
  EXPECT_EQ(j["file"], (dir_ / "scan.dat").string());
  EXPECT_EQ(j["format"], "raw");
  EXPECT_EQ(j["dimensions"], nlohmann::json::parse("[3, 2, 2]"));
  EXPECT_EQ(j["timesteps"], 1);
  EXPECT_EQ(j["spacing"], nlohmann::json::parse("[0.957, 0.957, 1.5]")) << "spacing as written, not 0.95700001";
  EXPECT_EQ(j["voxel_type"], "int16");
  EXPECT_EQ(j["min"], -5);
  EXPECT_EQ(j["max"], 6);
  EXPECT_EQ(j["header_offset"], 4);
  EXPECT_EQ(j["times"], nlohmann::json::parse("[0.0]"));
  EXPECT_EQ(j["world_extent"][2], 3.0);
}

TEST_F(VolumeFiles, UnknownExtensionListsTheSupportedOnes) {
  std::ofstream(dir_ / "volume.vtk") << "x";
  const std::string m = errorOf(dir_ / "volume.vtk");
  EXPECT_NE(m.find("volume.vtk"), std::string::npos) << m;
  EXPECT_NE(m.find("'.vtk'"), std::string::npos) << m;
  EXPECT_NE(m.find(".nii"), std::string::npos) << m;
  EXPECT_NE(m.find(".nii.gz"), std::string::npos) << m;
  std::ofstream(dir_ / "noext") << "x";
  EXPECT_NE(errorOf(dir_ / "noext").find("supported"), std::string::npos);
  EXPECT_THROW(describeVolumeFile(dir_ / "volume.vtk"), std::runtime_error);
  EXPECT_NE(supportedVolumeFileExtensions().find(".nii.gz"), std::string::npos);
}

TEST_F(VolumeFiles, MissingFilesAndMissingDescriptions) {
  EXPECT_NE(errorOf(dir_ / "nothing.nii.gz").find("no such file"), std::string::npos);
  EXPECT_NE(errorOf(dir_ / "nothing.vtk").find("no such file"), std::string::npos)
      << "a missing file is reported as missing, whatever its extension";
  std::ofstream(dir_ / "lonely.raw") << "xxxx";
  const std::string m = errorOf(dir_ / "lonely.raw");
  EXPECT_NE(m.find("lonely.raw.json"), std::string::npos) << m;
  std::ofstream(dir_ / "broken.json") << "{not json";
  EXPECT_NE(errorOf(dir_ / "broken.json").find("not valid JSON"), std::string::npos);
  std::ofstream(dir_ / "nofile.json") << R"({"format": "voxflow-raw", "dimensions": [1, 1, 1], "voxel_type": "uint8"})";
  EXPECT_NE(errorOf(dir_ / "nofile.json").find("\"file\""), std::string::npos);
}

TEST_F(VolumeFiles, RawDescriptionPointingAtShortFile) {
  std::ofstream(dir_ / "big.json") << R"({"format": "voxflow-raw", "file": "scan.dat",
      "dimensions": [30, 20, 20], "voxel_type": "int16"})";
  const std::string m = errorOf(dir_ / "big.json");
  EXPECT_NE(m.find("scan.dat"), std::string::npos) << m;
  EXPECT_NE(m.find("30x20x20 int16"), std::string::npos) << m;
}

}  // namespace
}  // namespace voxflow
