// An explicit label table given to VolumeSource (`label_table`): a plain
// integer volume (here raw) becomes a label map with the table's names and
// colours, the same table on every step; a float volume, or a table that
// names none of the volume's labels, is refused with the file named.
#include <gtest/gtest.h>

#include <cstdint>

#include "temp_dir_test.h"
#include "volume/volume_source/volume_source.h"

namespace voxflow::test {
namespace {

class LabelTableSource : public TempDirTest {
 protected:
  // A raw 4x4x2 volume of two steps holding the values `values` (cycled).
  std::filesystem::path rawVolume(const std::vector<std::uint8_t>& values) {
    std::string bytes;
    for (int i = 0; i < 4 * 4 * 2 * 2; ++i) bytes.push_back(static_cast<char>(values[i % values.size()]));
    return write("labels.raw", bytes);
  }
  void readRaw(VolumeSource& source, const std::filesystem::path& raw, const std::string& type = "uint8") {
    for (auto [id, value] : std::initializer_list<std::pair<const char*, nlohmann::json>>{
             {"source", "raw"}, {"file", raw.string()}, {"raw_dimensions", {4, 4, 2}}, {"raw_voxel_type", type},
             {"raw_timesteps", 2}})
      ASSERT_FALSE(source.property(id)->fromJson(value).has_value()) << id;
  }
  std::filesystem::path table() {
    return write("organs.ctbl", "# Color table file organs.ctbl\n0 Background 0 0 0 0\n1 liver 221 130 101 255\n"
                                "2 spleen 157 108 162 255\n");
  }
};

TEST_F(LabelTableSource, APlainVolumeBecomesALabelMapWithTheTablesNamesOnEveryStep) {
  VolumeSource source;
  readRaw(source, rawVolume({0, 1, 2, 3}));
  EvaluationContext ctx;
  source.run(ctx);
  ASSERT_TRUE(source.status().isReady()) << source.status().toString();
  const auto plain = std::static_pointer_cast<const Volume>(source.outport("volume")->anyData());
  EXPECT_FALSE(plain->isLabelMap());  // without a table: intensities

  ASSERT_FALSE(source.property("label_table")->fromJson(table().string()).has_value());
  source.run(ctx);
  ASSERT_TRUE(source.status().isReady()) << source.status().toString();
  const auto sequence = std::static_pointer_cast<const VolumeSequence>(source.outport("sequence")->anyData());
  ASSERT_EQ(sequence->size(), 2u);
  const auto table0 = sequence->step(0)->labels();
  ASSERT_TRUE(table0);
  EXPECT_EQ(sequence->step(1)->labels(), table0);  // one table: a label keeps its colour over time
  ASSERT_TRUE(table0->find(1) && table0->find(2) && table0->find(3));
  EXPECT_EQ(table0->find(1)->name, "liver");
  EXPECT_EQ(table0->find(2)->name, "spleen");
  EXPECT_NEAR(table0->find(1)->color.r, 221.0f / 255.0f, 1e-6f);
  EXPECT_EQ(table0->find(3)->name, "Label 3");  // present, not named: a default name
}

TEST_F(LabelTableSource, AFloatVolumeOrATableNamingNoneOfItsLabelsIsRefused) {
  {
    VolumeSource source;
    std::string floats(4 * 4 * 2 * 2 * 4, '\0');
    readRaw(source, write("float.raw", floats), "float32");
    ASSERT_FALSE(source.property("label_table")->fromJson(table().string()).has_value());
    EvaluationContext ctx;
    source.run(ctx);
    ASSERT_FALSE(source.status().isReady());
    const std::string why = source.status().toString();
    EXPECT_NE(why.find("float.raw"), std::string::npos) << why;
    EXPECT_NE(why.find("float voxels"), std::string::npos) << why;
    EXPECT_NE(why.find("clear label_table"), std::string::npos) << why;
  }
  {
    VolumeSource source;
    readRaw(source, rawVolume({0, 7, 9}));
    ASSERT_FALSE(source.property("label_table")->fromJson(table().string()).has_value());
    EvaluationContext ctx;
    source.run(ctx);
    ASSERT_FALSE(source.status().isReady());
    const std::string why = source.status().toString();
    EXPECT_NE(why.find("names none of the labels in the volume (7, 9)"), std::string::npos) << why;
  }
  {
    VolumeSource source;
    readRaw(source, rawVolume({0, 1}));
    ASSERT_FALSE(source.property("label_table")->fromJson((dir_ / "missing.ctbl").string()).has_value());
    EvaluationContext ctx;
    source.run(ctx);
    ASSERT_FALSE(source.status().isReady());
    EXPECT_NE(source.status().toString().find("missing.ctbl"), std::string::npos) << source.status().toString();
  }
}

}  // namespace
}  // namespace voxflow::test
