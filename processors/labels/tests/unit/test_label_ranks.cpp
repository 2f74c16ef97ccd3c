// label_ranks.h: a label map's values replaced by their ranks among the
// values present, as the LabelRenderer draws maps whose values its style
// texture cannot index. Every voxel of every layer keeps which label it has.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "labels/label_ranks.h"

namespace voxflow {
namespace {

std::shared_ptr<Volume> uint32Map(const std::vector<std::uint32_t>& values, glm::ivec3 dims, int layers) {
  std::vector<std::byte> bytes(values.size() * 4);
  std::memcpy(bytes.data(), values.data(), bytes.size());
  auto v = std::make_shared<Volume>(dims, VoxelType::UInt32, layers, std::move(bytes), glm::vec3(0.5f, 1.0f, 2.0f));
  glm::mat4 placed(2.0f);
  placed[3] = glm::vec4(5.0f, 6.0f, 7.0f, 1.0f);
  v->setModelToWorld(placed);
  return v;
}

TEST(LabelRanks, EveryVoxelOfEveryLayerBecomesItsValuesRank) {
  // Two layers, interleaved: layer 0 holds 0 and 614454277 (an Allen
  // mouse-brain id), layer 1 holds 0, 7 and 4294967295.
  const std::vector<std::uint32_t> voxels{0, 0, 614454277u, 7, 614454277u, 4294967295u, 0, 7};
  const auto map = uint32Map(voxels, {4, 1, 1}, 2);
  const RankedLabels ranked = rankLabels(*map);
  EXPECT_EQ(ranked.values, (std::vector<std::uint32_t>{0, 7, 614454277u, 4294967295u}));
  ASSERT_TRUE(ranked.volume);
  const Volume& r = *ranked.volume;
  EXPECT_EQ(r.voxelType(), VoxelType::UInt16);
  EXPECT_EQ(r.channels(), 2);
  EXPECT_EQ(r.dimensions(), map->dimensions());
  EXPECT_EQ(r.spacing(), map->spacing());
  EXPECT_EQ(r.modelToWorld(), map->modelToWorld());
  for (int x = 0; x < 4; ++x)
    for (int layer = 0; layer < 2; ++layer) {
      const auto value = voxels[static_cast<std::size_t>(x * 2 + layer)];
      EXPECT_EQ(ranked.values[static_cast<std::size_t>(r.valueAt(x, 0, 0, layer))], value) << x << ", layer " << layer;
    }
  EXPECT_EQ(ranked.rankOf(614454277u), 2u);
  EXPECT_FALSE(ranked.rankOf(8)) << "no voxel holds 8";
}

TEST(LabelRanks, MoreThan65536ValuesTakeUInt32Ranks) {
  std::vector<std::uint32_t> voxels(70000);
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<std::uint32_t>(i) * 60000u;
  const RankedLabels ranked = rankLabels(*uint32Map(voxels, {70000, 1, 1}, 1));
  ASSERT_EQ(ranked.values.size(), 70000u);
  EXPECT_EQ(ranked.volume->voxelType(), VoxelType::UInt32);
  EXPECT_EQ(ranked.volume->valueAt(69999, 0, 0), 69999.0);
}

}  // namespace
}  // namespace voxflow
