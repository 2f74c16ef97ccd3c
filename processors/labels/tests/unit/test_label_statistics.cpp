// LabelStatistics on label maps of known geometry: a box's voxel count,
// volume and bounding boxes are exact (anisotropic spacing included), a
// sphere's count is the count of voxel centres inside it, every value
// present gets a row, and the CSV and JSON files are written only where the
// output policy allows.
#include <gmock/gmock.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "labels/label_statistics/label_statistics.h"
#include "labels/label_styles.h"
#include "labels/tests/label_volumes.h"
#include "temp_dir_test.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "voxflow/workspace/output_policy.h"

namespace voxflow::test {
namespace {

using ::testing::HasSubstr;

// Label 3 ("box") in x 2..5, y 1..3, z 4..8 of a 10 x 6 x 12 grid of 0.5 x 1 x 2 mm voxels.
std::shared_ptr<Volume> box() {
  return labelMap({10, 6, 12}, {0.5f, 1.0f, 2.0f}, {namedLabel(3, "box, left", {0, 1, 0})}, [](int x, int y, int z) {
    return x >= 2 && x <= 5 && y >= 1 && y <= 3 && z >= 4 && z <= 8 ? 3 : 0;
  });
}

TEST(LabelStatistics, ABoxIsMeasuredExactly) {
  const auto v = box();
  const LabelStatisticsTable t = measureLabels(*v, LabelStyles::presentLabels(*v, "x"));
  ASSERT_EQ(t.rows.size(), 1u);
  const LabelMeasurement& r = t.rows[0];
  EXPECT_EQ(r.value, 3u);
  EXPECT_EQ(r.name, "box, left");
  EXPECT_EQ(r.voxels, 4u * 3u * 5u);
  EXPECT_DOUBLE_EQ(t.voxelVolumeMm3, 1.0);
  EXPECT_DOUBLE_EQ(r.volumeMm3, 60.0);
  EXPECT_EQ(r.voxelMin, glm::ivec3(2, 1, 4));
  EXPECT_EQ(r.voxelMax, glm::ivec3(5, 3, 8));
  // The volume is centred: x from -2.5 mm, y from -3, z from -12; the box's
  // cells span x 1..3 mm, y 1..4 mm, z 4..9 voxels of 2 mm.
  const glm::dvec3 lo(-2.5 + 2 * 0.5, -3.0 + 1, -12.0 + 4 * 2), hi(-2.5 + 6 * 0.5, -3.0 + 4, -12.0 + 9 * 2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(r.worldMin[k], lo[k], 1e-5) << k;
    EXPECT_NEAR(r.worldMax[k], hi[k], 1e-5) << k;
  }
}

TEST(LabelStatistics, ASphereCountsTheVoxelCentresInside) {
  const auto v = labelSphere(32, 9.5f, glm::vec3(0.8f));
  std::uint64_t inside = 0;
  glm::ivec3 lo(32), hi(-1);
  const glm::vec3 c(15.5f);
  for (int z = 0; z < 32; ++z)
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x)
        if (glm::length(glm::vec3(x, y, z) - c) <= 9.5f) {
          ++inside;
          lo = glm::min(lo, glm::ivec3(x, y, z));
          hi = glm::max(hi, glm::ivec3(x, y, z));
        }
  const LabelStatisticsTable t = measureLabels(*v, LabelStyles::presentLabels(*v, "x"));
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].voxels, inside);
  EXPECT_NEAR(t.rows[0].volumeMm3, static_cast<double>(inside) * 0.8 * 0.8 * 0.8, 1e-6 * inside);
  EXPECT_EQ(t.rows[0].voxelMin, lo);
  EXPECT_EQ(t.rows[0].voxelMax, hi);
  EXPECT_EQ(lo + hi, glm::ivec3(31)) << "symmetric about the centre";
}

TEST(LabelStatistics, UnnamedValuesGetARowAndAbsentLabelsAnEmptyOne) {
  const auto v = labelMap({4, 1, 1}, glm::vec3(1.0f), {namedLabel(1, "a", {1, 0, 0}), namedLabel(2, "b", {0, 1, 0})},
                          [](int x, int, int) { return x < 2 ? 1 : 5; });
  const LabelStatisticsTable t = measureLabels(*v, LabelStyles::presentLabels(*v, "x"));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0].voxels, 2u);
  EXPECT_EQ(t.rows[1].voxels, 0u);  // "b" is named but absent
  EXPECT_EQ(t.rows[2].name, "Label 5");
  EXPECT_EQ(t.rows[2].voxels, 2u);
  const std::string csv = t.csv();
  EXPECT_THAT(csv, HasSubstr("\n1,a,2,2,0,0,0,1,0,0,-2,-0.5,-0.5,0,0.5,0.5\n"));
  EXPECT_THAT(csv, HasSubstr("\n2,b,0,0,,,,,,,,,,,,\n"));
  const auto j = nlohmann::json::parse(t.json());
  EXPECT_EQ(j["labels"][1]["voxel_box"], nullptr);
  EXPECT_EQ(j["labels"][2]["voxel_box"]["max"], nlohmann::json::array({3, 0, 0}));
}

class LabelStatisticsFiles : public TempDirTest {};

TEST_F(LabelStatisticsFiles, WrittenAsCsvAndJsonOnlyWhereAllowed) {
  Network net;
  net.add(std::make_unique<GivenLabels>(box()), "source");
  auto& stats = static_cast<LabelStatistics&>(net.add(std::make_unique<LabelStatistics>(), "stats"));
  net.connect("source.volume", "stats.volume");
  ASSERT_FALSE(stats.property("file")->fromJson((dir_ / "box.csv").string()).has_value());
  OutputPolicy outputs;
  outputs.allowFolder(dir_);
  EvaluationContext ctx;
  ctx.outputs = &outputs;
  Evaluator(net).evaluate(ctx);
  ASSERT_TRUE(stats.status().isReady()) << stats.status().toString();
  std::stringstream csv;
  csv << std::ifstream(dir_ / "box.csv").rdbuf();
  EXPECT_THAT(csv.str(), HasSubstr("3,\"box, left\",60,60,2,1,4,5,3,8,"));

  ASSERT_FALSE(stats.property("file")->fromJson((dir_ / "box.json").string()).has_value());
  Evaluator(net).evaluate(ctx);
  ASSERT_TRUE(stats.status().isReady()) << stats.status().toString();
  std::ifstream in(dir_ / "box.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["labels"][0]["voxels"], 60);
  EXPECT_EQ(j["labels"][0]["volume_mm3"], 60.0);
  EXPECT_EQ(stats.writeCount(), 2);

  // Without a policy nothing is written and the status says why.
  ASSERT_FALSE(stats.property("file")->fromJson((dir_ / "other.csv").string()).has_value());
  EvaluationContext bare;
  Evaluator(net).evaluate(bare);
  EXPECT_TRUE(stats.status().isError());
  EXPECT_FALSE(std::filesystem::exists(dir_ / "other.csv"));
  // A file of another kind is refused by name.
  ASSERT_FALSE(stats.property("file")->fromJson((dir_ / "box.txt").string()).has_value());
  Evaluator(net).evaluate(ctx);
  EXPECT_THAT(stats.status().toString(), HasSubstr("must end in .csv or .json"));
}

}  // namespace
}  // namespace voxflow::test
