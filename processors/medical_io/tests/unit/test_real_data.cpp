// The real volumes of ../shared/DATA.md, read from the data cache that
// scripts/fetch-data.sh fills (default <repo>/data-cache, or
// $VOXFLOW_DATA_DIR). Skipped, with a message saying how to get the data,
// when the cache is not there.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "medical_io/nifti_reader.h"
#include "voxflow/io/raw_reader.h"
#include "voxflow/io/volume_file.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;

fs::path dataDir() {
  if (const char* env = std::getenv("VOXFLOW_DATA_DIR"); env && *env) return env;
  return fs::path(VOXFLOW_SOURCE_DIR) / "data-cache";
}

// Skips the calling test when `relative` is not in the cache.
#define REQUIRE_DATA(var, relative)                                                              \
  const fs::path var = dataDir() / (relative);                                                   \
  if (!fs::exists(var))                                                                          \
  GTEST_SKIP() << "real data missing: " << var.string()                                          \
               << " -- run scripts/fetch-data.sh (or set VOXFLOW_DATA_DIR) to fetch it"

TEST(RealData, MriTemplateCh2) {
  REQUIRE_DATA(path, "mri/ch2.nii.gz");
  const VolumeSequence seq = readNifti(path);
  ASSERT_EQ(seq.size(), 1u);
  const Volume& v = *seq.step(0);
  EXPECT_EQ(v.dimensions(), glm::ivec3(181, 217, 181));
  EXPECT_EQ(v.voxelType(), VoxelType::UInt8);
  EXPECT_EQ(v.spacing(), glm::vec3(1.0f));
  EXPECT_EQ(v.valueRange().x, 0.0);
  EXPECT_GT(v.valueRange().y, 200.0);
  // Brain in the middle, air in the corner.
  EXPECT_GT(v.valueAt(90, 108, 90), 20.0);
  EXPECT_EQ(v.valueAt(0, 0, 0), 0.0);
  const auto info = readNiftiHeader(path);
  EXPECT_TRUE(info.compressed);
  EXPECT_EQ(info.storedType, "uint8");
}

TEST(RealData, Fmri4D) {
  REQUIRE_DATA(path, "fmri/example4d.nii.gz");
  const VolumeSequence seq = loadVolumeFile(path);
  ASSERT_EQ(seq.size(), 2u);
  EXPECT_DOUBLE_EQ(seq.time(0), 0.0);
  EXPECT_DOUBLE_EQ(seq.time(1), 2.0) << "TR 2000 ms";
  for (std::size_t t = 0; t < 2; ++t) {
    EXPECT_EQ(seq.step(t)->dimensions(), glm::ivec3(128, 96, 24));
    EXPECT_EQ(seq.step(t)->voxelType(), VoxelType::Int16);
  }
  EXPECT_NEAR(seq.step(0)->spacing().x, 2.0f, 1e-5f);
  EXPECT_NEAR(seq.step(0)->spacing().z, 2.2f, 1e-5f);
  const auto j = describeVolumeFile(path);
  EXPECT_EQ(j["dimensions"], nlohmann::json::parse("[128, 96, 24]"));
  EXPECT_EQ(j["timesteps"], 2);
  EXPECT_EQ(j["voxel_type"], "int16");
}

TEST(RealData, CtHeadRaw) {
  REQUIRE_DATA(path, "ct-head/matrix.dat");
  RawVolumeDescription d;
  d.dims = {256, 256, 108};
  d.voxelType = VoxelType::Int16;
  d.spacing = {0.957f, 0.957f, 1.5f};
  const VolumeSequence seq = readRawVolume(path, d);
  const Volume& v = *seq.step(0);
  // Hounsfield units: air at -1024; main.plist says the range goes to 3033,
  // the voxels of this copy reach 2986.
  EXPECT_EQ(v.valueRange().x, -1024.0);
  EXPECT_GT(v.valueRange().y, 2900.0);
  EXPECT_LE(v.valueRange().y, 3033.0);
  EXPECT_LT(v.valueAt(0, 0, 0), -900.0) << "air in the corner";

  // Through the sidecar that fetch-data.sh writes, with main.plist's spacing.
  const fs::path sidecar = dataDir() / "ct-head/matrix.dat.json";
  if (!fs::exists(sidecar)) GTEST_SKIP() << sidecar.string() << " missing -- rerun scripts/fetch-data.sh";
  const VolumeSequence viaFile = loadVolumeFile(path);
  EXPECT_NEAR(viaFile.step(0)->spacing().x, 0.95703125f, 1e-6f);
  EXPECT_NEAR(viaFile.step(0)->spacing().z, 1.5f, 1e-6f);
  EXPECT_TRUE(std::equal(v.bytes().begin(), v.bytes().end(), viaFile.step(0)->bytes().begin()));
}

TEST(RealData, TruncatedCopyOfCh2IsAClearError) {
  REQUIRE_DATA(path, "mri/ch2.nii.gz");
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path cut = fs::temp_directory_path() / ("voxflow-test-cut-" + std::to_string(::getpid()) + "-ch2.nii.gz");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  ::testing::internal::CaptureStderr();
  std::string message;
  try {
    readNifti(cut);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  fs::remove(cut);
  EXPECT_NE(message.find("ch2.nii.gz: header says 181x217x181 uint8 (7.1 MB"), std::string::npos) << message;
  EXPECT_NE(message.find("holds only"), std::string::npos) << message;
}

TEST(RealData, DicomSeriesIsThere) {
  REQUIRE_DATA(dir, "dicom");
  for (int i = 1; i <= 20; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "brain_%03d.dcm", i);
    const fs::path f = dir / name;
    ASSERT_TRUE(fs::exists(f)) << f;
    std::ifstream in(f, std::ios::binary);
    char magic[4] = {};
    in.seekg(128);
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic, 4), "DICM") << f;
  }
}

}  // namespace
}  // namespace voxflow
