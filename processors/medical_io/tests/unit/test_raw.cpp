// The raw reader: header offsets, byte order, several time steps, and a file
// too short for its description (a clear error, not garbage voxels).
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "temp_dir_test.h"

#include "medical_io/raw_description_json.h"
#include "voxflow/io/raw_reader.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;

template <typename T>
std::string pack(const std::vector<T>& values, bool bigEndian) {
  std::string out;
  for (T v : values) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (bigEndian) std::reverse(b, b + sizeof(T));
    out.append(reinterpret_cast<const char*>(b), sizeof(T));
  }
  return out;
}

class RawFiles : public voxflow::test::TempDirTest {
 protected:
};

TEST_F(RawFiles, ReadsLittleEndianInt16AfterAnOddHeader) {
  std::vector<std::int16_t> values;
  for (int i = 0; i < 2 * 3 * 4 * 2; ++i) values.push_back(static_cast<std::int16_t>(i * 100 - 1024));
  const auto path = write("ct.raw", std::string("HEADER!", 7) + pack(values, false) + "trailing bytes are ignored");
  RawVolumeDescription d;
  d.dims = {2, 3, 4};
  d.voxelType = VoxelType::Int16;
  d.spacing = {0.5f, 0.5f, 1.25f};
  d.headerOffset = 7;
  d.timesteps = 2;
  const VolumeSequence seq = readRawVolume(path, d);
  ASSERT_EQ(seq.size(), 2u);
  EXPECT_EQ(seq.time(0), 0.0);
  EXPECT_EQ(seq.time(1), 1.0);
  const auto a = seq.step(0), b = seq.step(1);
  EXPECT_EQ(a->dimensions(), glm::ivec3(2, 3, 4));
  EXPECT_EQ(a->spacing(), glm::vec3(0.5f, 0.5f, 1.25f));
  EXPECT_EQ(a->voxelType(), VoxelType::Int16);
  EXPECT_EQ(a->valueAt(0, 0, 0), -1024.0);
  EXPECT_EQ(a->valueAt(1, 0, 0), -924.0);
  EXPECT_EQ(a->valueAt(0, 1, 0), -824.0);
  EXPECT_EQ(a->valueAt(1, 2, 3), 23 * 100 - 1024.0);
  EXPECT_EQ(b->valueAt(0, 0, 0), 24 * 100 - 1024.0);
  EXPECT_EQ(b->valueRange(), glm::dvec2(24 * 100 - 1024.0, 47 * 100 - 1024.0));
}

TEST_F(RawFiles, ReadsBigEndianUInt16AndFloat32) {
  const std::vector<std::uint16_t> u{1, 256, 65535, 0x1234};
  RawVolumeDescription d;
  d.dims = {4, 1, 1};
  d.voxelType = VoxelType::UInt16;
  d.bigEndian = true;
  d.headerOffset = 3;
  const auto v = readRawVolume(write("be16.raw", "abc" + pack(u, true)), d).step(0);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(v->valueAt(i, 0, 0), u[i]) << i;

  const std::vector<float> f{-1.5f, 1e-3f, 1e6f, 0.0f};
  d.voxelType = VoxelType::Float32;
  d.headerOffset = 0;
  const auto w = readRawVolume(write("bef.raw", pack(f, true)), d).step(0);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(w->valueAt(i, 0, 0), f[i]) << i;

  d.bigEndian = false;  // the same bytes read the other way give other values
  const auto x = readRawVolume(dir_ / "bef.raw", d).step(0);
  EXPECT_NE(x->valueAt(0, 0, 0), -1.5);
}

TEST_F(RawFiles, TooShortFileIsAClearError) {
  RawVolumeDescription d;
  d.dims = {256, 256, 108};
  d.voxelType = VoxelType::Int16;
  const auto path = write("matrix.dat", std::string(3000000, '\0'));
  try {
    readRawVolume(path, d);
    FAIL() << "no error for a short file";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path.string()), std::string::npos) << m;
    EXPECT_NE(m.find("256x256x108 int16"), std::string::npos) << m;
    EXPECT_NE(m.find("14155776 bytes"), std::string::npos) << m;
    EXPECT_NE(m.find("only 3000000 bytes"), std::string::npos) << m;
  }
  // One byte short because of the header offset.
  d.dims = {4, 4, 4};
  d.voxelType = VoxelType::UInt8;
  d.headerOffset = 1;
  EXPECT_THROW(readRawVolume(write("short.raw", std::string(64, 'x')), d), std::runtime_error);
  d.headerOffset = 0;
  EXPECT_NO_THROW(readRawVolume(dir_ / "short.raw", d));
  d.timesteps = 2;
  EXPECT_THROW(readRawVolume(dir_ / "short.raw", d), std::runtime_error);
}

TEST_F(RawFiles, ImpossibleDescriptionsAndMissingFiles) {
  RawVolumeDescription d;
  d.dims = {0, 4, 4};
  EXPECT_THROW(readRawVolume(write("x.raw", "x"), d), std::invalid_argument);
  d.dims = {1, 1, 1};
  d.timesteps = 0;
  EXPECT_THROW(readRawVolume(dir_ / "x.raw", d), std::invalid_argument);
  d.timesteps = 1;
  try {
    readRawVolume(dir_ / "missing.raw", d);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readRawVolume(dir_, d), std::runtime_error) << "a folder is not a raw file";
}

TEST(RawDescriptionJson, RoundTrip) {
  RawVolumeDescription d;
  d.dims = {256, 256, 108};
  d.voxelType = VoxelType::Int16;
  d.spacing = {0.957f, 0.957f, 1.5f};
  d.bigEndian = true;
  d.headerOffset = 12;
  d.timesteps = 3;
  const auto j = rawDescriptionToJson(d, "matrix.dat");
  EXPECT_EQ(j["format"], "voxflow-raw");
  EXPECT_EQ(j["file"], "matrix.dat");
  const auto back = rawDescriptionFromJson(j, "test");
  EXPECT_EQ(back.dims, d.dims);
  EXPECT_EQ(back.voxelType, d.voxelType);
  EXPECT_EQ(back.spacing, d.spacing);
  EXPECT_EQ(back.bigEndian, d.bigEndian);
  EXPECT_EQ(back.headerOffset, d.headerOffset);
  EXPECT_EQ(back.timesteps, d.timesteps);

  // Optional fields take the defaults.
  const auto minimal = rawDescriptionFromJson(
      nlohmann::json::parse(R"({"format": "voxflow-raw", "dimensions": [2, 3, 4], "voxel_type": "uint8"})"), "t");
  EXPECT_EQ(minimal.spacing, glm::vec3(1.0f));
  EXPECT_FALSE(minimal.bigEndian);
  EXPECT_EQ(minimal.headerOffset, 0u);
  EXPECT_EQ(minimal.timesteps, 1);
}

TEST(RawDescriptionJson, ReportsEveryProblemAtOnce) {
  const auto j = nlohmann::json::parse(
      R"({"format": "raw", "dimensions": [2, 0, 4], "voxel_type": "int32", "spacing": [1, 1],
          "big_endian": "no", "header_offset": -1, "timesteps": 0})");
  try {
    rawDescriptionFromJson(j, "bad.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    for (const char* key : {"format", "dimensions", "voxel_type", "spacing", "big_endian", "header_offset", "timesteps"}) {
      EXPECT_NE(m.find(std::string("\"") + key + "\""), std::string::npos) << key << " not reported in: " << m;
    }
    EXPECT_NE(m.find("bad.json: "), std::string::npos) << m;
  }
  EXPECT_THROW(rawDescriptionFromJson(nlohmann::json::array(), "x"), std::runtime_error);
}

}  // namespace
}  // namespace voxflow
