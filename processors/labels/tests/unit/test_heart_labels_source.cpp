// The heart phantom's label maps reach a network through VolumeSource
// (`phantom: heart-labels`), every step a label map with the tissue table,
// on the intensity phantom's grid, so the label processors take them as
// they are.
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

}  // namespace
}  // namespace voxflow::test
