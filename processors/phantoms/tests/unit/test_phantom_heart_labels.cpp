// The heart phantom's tissues as a label map: every voxel holds the tissue
// that HeartGeometry::tissueAt gives at its centre, at every step; each step
// carries the named, coloured table; the grid, spacing and times are the
// intensity phantom's, so both overlay exactly.
#include <set>

#include <gtest/gtest.h>

#include "phantoms/heart.h"
#include "phantoms/heart_labels.h"
#include "phantoms/phantom.h"

namespace voxflow {
namespace {

TEST(HeartLabels, EveryVoxelIsTheTissueAtItsCentre) {
  const HeartGeometry g;
  const VolumeSequence labels = makeHeartLabels(48, g);
  const VolumeSequence heart = makeHeart(48, g);
  ASSERT_EQ(labels.size(), heart.size());
  for (std::size_t t : {std::size_t{0}, std::size_t{4}}) {
    const Volume& v = *labels.step(t);
    ASSERT_TRUE(v.isLabelMap());
    EXPECT_EQ(v.dimensions(), heart.step(t)->dimensions());
    EXPECT_EQ(v.spacing(), heart.step(t)->spacing());
    EXPECT_EQ(v.modelToWorld(), heart.step(t)->modelToWorld());
    EXPECT_EQ(labels.time(t), heart.time(t));
    std::set<int> seen;
    for (int z = 0; z < 48; ++z)
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
          // As the painter computes it (rasterize.h), to the last bit.
          const glm::vec3 centre = (glm::vec3(x, y, z) + 0.5f) * (1.0f / 48.0f);
          const int expected = static_cast<int>(g.tissueAt(centre, static_cast<int>(t)));
          ASSERT_EQ(static_cast<int>(v.valueAt(x, y, z)), expected) << x << "," << y << "," << z << " step " << t;
          seen.insert(expected);
        }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(kHeartTissueCount)) << "every tissue and the background";
  }
  // The ventricles move: steps 0 and 4 differ.
  const auto a = labels.step(0)->bytes(), b = labels.step(4)->bytes();
  EXPECT_FALSE(std::equal(a.begin(), a.end(), b.begin()));
}

TEST(HeartLabels, TheTableNamesEveryTissue) {
  const auto table = heartLabelTable();
  ASSERT_EQ(table->size(), static_cast<std::size_t>(kHeartTissueCount - 1));
  EXPECT_EQ(table->find(static_cast<std::uint32_t>(HeartTissue::Myocardium))->name, "myocardium");
  EXPECT_EQ(table->find(static_cast<std::uint32_t>(HeartTissue::Blood))->name, "blood");
  EXPECT_EQ(table->find(0), nullptr) << "background is no label";
  std::set<std::string> names;
  for (const Label& l : table->labels()) names.insert(l.name);
  EXPECT_EQ(names.size(), table->size());
  // Through the phantom names, as VolumeSource and the CLI ask for it.
  ASSERT_EQ(phantomFromName("heart-labels"), Phantom::HeartLabels);
  const VolumeSequence seq = makePhantom(Phantom::HeartLabels, 16);
  EXPECT_EQ(seq.size(), 8u);
  EXPECT_EQ(seq.step(3)->labels(), table);
  EXPECT_THROW(makeHeartLabels(4), std::invalid_argument);
}

}  // namespace
}  // namespace voxflow
