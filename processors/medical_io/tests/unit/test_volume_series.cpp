// Time series from numbered files: the pattern expands in order (from 0 or
// 1), steps join with their times, and a step on another grid is refused
// naming the file and what differs.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "temp_dir_test.h"
#include "voxflow/io/volume_file.h"
#include "voxflow/io/volume_series.h"

namespace voxflow {
namespace {

class VolumeSeries : public voxflow::test::TempDirTest {
 protected:
  // heart_NN.json + heart_NN.raw: dims^3 uint8 filled with `value`.
  void step(const std::string& stem, int dims, std::uint8_t value) {
    write(stem + ".raw", std::string(static_cast<std::size_t>(dims * dims * dims), static_cast<char>(value)));
    write(stem + ".json", R"({"format": "voxflow-raw", "file": ")" + stem + R"(.raw", "dimensions": [)" +
                              std::to_string(dims) + "," + std::to_string(dims) + "," + std::to_string(dims) +
                              R"(], "voxel_type": "uint8"})");
  }
};

TEST_F(VolumeSeries, ANumberedPatternIsReadInOrder) {
  for (int i = 1; i <= 3; ++i) step("heart_0" + std::to_string(i), 4, static_cast<std::uint8_t>(10 * i));
  EXPECT_TRUE(isNumberedPattern(dir_ / "heart_%02d.json"));
  EXPECT_FALSE(isNumberedPattern(dir_ / "heart_01.json"));
  const auto files = expandNumberedPattern(dir_ / "heart_%02d.json");
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[2].filename(), "heart_03.json");
  const VolumeSequence seq = loadVolumeFile(dir_ / "heart_%02d.json");
  ASSERT_EQ(seq.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(seq.step(i)->valueAt(1, 2, 3), 10.0 * (i + 1));
    EXPECT_DOUBLE_EQ(seq.time(i), i);
    EXPECT_EQ(seq.step(i)->dataRange(), glm::dvec2(10, 30)) << "one data range for the series";
  }
  const auto j = describeVolumeFile(dir_ / "heart_%02d.json");
  EXPECT_EQ(j["timesteps"], 3);
  EXPECT_EQ(j["files"].size(), 3u);
  EXPECT_EQ(j["min"], 10);
  EXPECT_EQ(j["max"], 30);
  const VolumeSequence listed = loadVolumeSeries(medicalVolumeReaders(), {files[2], files[0]});
  EXPECT_EQ(listed.step(0)->valueAt(0, 0, 0), 30.0) << "a list keeps the order given";
}

TEST_F(VolumeSeries, AStepOnAnotherGridIsRefusedNamingIt) {
  step("t0", 4, 1);
  step("t1", 4, 2);
  step("t2", 5, 3);
  std::string m;
  try {
    loadVolumeFile(dir_ / "t%d.json");
  } catch (const std::runtime_error& e) {
    m = e.what();
  }
  EXPECT_NE(m.find("t2.json: is 5x5x5, not 4x4x4"), std::string::npos) << m;
  EXPECT_NE(m.find("t0.json"), std::string::npos) << m;
  try {
    loadVolumeFile(dir_ / "none_%03d.json");
    m.clear();
  } catch (const std::runtime_error& e) {
    m = e.what();
  }
  EXPECT_NE(m.find("none_000.json"), std::string::npos) << m;
}

}  // namespace
}  // namespace voxflow
