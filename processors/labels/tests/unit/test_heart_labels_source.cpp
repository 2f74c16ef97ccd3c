// The heart phantom's label maps reach a network through VolumeSource
// (`phantom: heart-labels`), every step a label map with the tissue table,
// on the intensity phantom's grid, so the label processors take them as
// they are; `phantom: heart-infarct` adds a second layer of overlapping
// segments.
#include <gtest/gtest.h>

#include "labels/label_statistics/label_statistics_table.h"
#include "labels/label_styles.h"
#include "phantoms/heart_labels.h"
#include "volume/volume_source/volume_source.h"
#include "voxflow/graph/network.h"

namespace voxflow::test {
namespace {

TEST(HeartLabelsSource, VolumeSourceGivesTheLabelMapsOfTheHeartPhantom) {
  VolumeSource source;
  ASSERT_FALSE(source.property("phantom")->fromJson("heart-labels").has_value());
  ASSERT_FALSE(source.property("phantom_size")->fromJson(32).has_value());
  ASSERT_FALSE(source.property("timestep")->fromJson(4).has_value());
  EvaluationContext ctx;
  source.run(ctx);
  ASSERT_TRUE(source.status().isReady()) << source.status().toString();
  const auto sequence = std::static_pointer_cast<const VolumeSequence>(source.outport("sequence")->anyData());
  const auto volume = std::static_pointer_cast<const Volume>(source.outport("volume")->anyData());
  ASSERT_TRUE(sequence && volume);
  EXPECT_EQ(sequence->size(), 8u);
  EXPECT_EQ(volume, sequence->step(4));
  ASSERT_TRUE(volume->isLabelMap());
  EXPECT_EQ(volume->labels(), heartLabelTable());
  // The systolic step's blood is smaller than the diastolic one's.
  const auto blood = [&](const Volume& v) {
    const auto t = measureLabels(v, LabelStyles::presentLabels(v, "x"));
    for (const auto& r : t.rows)
      if (r.name == "blood") return r.voxels;
    return std::uint64_t{0};
  };
  EXPECT_LT(blood(*sequence->step(4)), blood(*sequence->step(0)));
}

TEST(HeartLabelsSource, TheInfarctPhantomOverlapsTheMyocardiumInASecondLayer) {
  VolumeSource source;
  ASSERT_FALSE(source.property("phantom")->fromJson("heart-infarct").has_value());
  ASSERT_FALSE(source.property("phantom_size")->fromJson(48).has_value());
  EvaluationContext ctx;
  source.run(ctx);
  ASSERT_TRUE(source.status().isReady()) << source.status().toString();
  const auto sequence = std::static_pointer_cast<const VolumeSequence>(source.outport("sequence")->anyData());
  ASSERT_TRUE(sequence);
  const VolumeSequence tissues = makeHeartLabels(48);
  for (std::size_t t = 0; t < sequence->size(); ++t) {
    const Volume& v = *sequence->step(t);
    ASSERT_EQ(v.channels(), 2);
    EXPECT_EQ(v.labels(), heartInfarctLabelTable());
    EXPECT_EQ(v.labels()->find(1, 0)->name, "body");
    EXPECT_EQ(v.labels()->find(1, 1)->name, "infarct");
    // Layer 0 is the tissue map itself; every infarct voxel is myocardium there.
    std::uint64_t infarct = 0, outside = 0;
    const glm::ivec3 d = v.dimensions();
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x) {
          ASSERT_EQ(v.valueAt(x, y, z, 0), tissues.step(t)->valueAt(x, y, z));
          if (v.valueAt(x, y, z, 1) != 1.0) continue;
          ++infarct;
          outside += v.valueAt(x, y, z, 0) != static_cast<double>(HeartTissue::Myocardium) ? 1 : 0;
        }
    EXPECT_GT(infarct, 20u) << "step " << t;
    EXPECT_EQ(outside, 0u) << "step " << t;
  }
  // LabelStatistics counts both the myocardium and, in it, the infarct.
  const auto stats = measureLabels(*sequence->step(0), LabelStyles::presentLabels(*sequence->step(0), "x"));
  EXPECT_EQ(stats.layers, 2);
  EXPECT_EQ(stats.rows.back().name, "infarct");
  EXPECT_EQ(stats.rows.back().layer, 1);
}

}  // namespace
}  // namespace voxflow::test
