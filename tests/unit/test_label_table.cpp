// Label tables and what a Volume does with them and with several channels.
#include <gtest/gtest.h>

#include <cstring>

#include "voxflow/data/label_table.h"
#include "voxflow/data/volume.h"

namespace voxflow {
namespace {

Label label(std::uint32_t value, std::string name, glm::vec4 color = glm::vec4(1.0f)) {
  Label l;
  l.value = value;
  l.name = std::move(name);
  l.color = color;
  return l;
}

std::vector<std::byte> bytesOf(const std::vector<std::uint8_t>& v) {
  std::vector<std::byte> out(v.size());
  std::memcpy(out.data(), v.data(), v.size());
  return out;
}

TEST(LabelTable, KeepsLabelsSortedAndFindsThem) {
  LabelTable t({label(3, "liver"), label(1, "vessel"), label(7, "tumour")});
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.labels()[0].name, "vessel");
  EXPECT_EQ(t.labels()[2].value, 7u);
  ASSERT_NE(t.find(3), nullptr);
  EXPECT_EQ(t.find(3)->name, "liver");
  EXPECT_EQ(t.find(2), nullptr);
  EXPECT_EQ(t.find(8), nullptr);
}

TEST(LabelTable, RefusesRepeatedValuesAndBadColours) {
  EXPECT_THROW(LabelTable({label(1, "a"), label(1, "b")}), std::invalid_argument);
  EXPECT_THROW(LabelTable({label(1, "a", glm::vec4(1.5f, 0, 0, 1))}), std::invalid_argument);
  EXPECT_THROW(LabelTable({label(1, "a", glm::vec4(NAN, 0, 0, 1))}), std::invalid_argument);
}

TEST(LabelTable, CoveringNamesEveryPresentValue) {
  LabelTable named({label(2, "kidney", glm::vec4(0.5f, 0.25f, 0.0f, 1.0f))});
  LabelTable t = LabelTable::covering({0, 5, 2, 2, 0}, named);
  ASSERT_EQ(t.size(), 2u);  // 0 is background unless named
  EXPECT_EQ(t.labels()[0].name, "kidney");
  EXPECT_EQ(t.labels()[0].color, glm::vec4(0.5f, 0.25f, 0.0f, 1.0f));
  EXPECT_EQ(t.labels()[1].name, "Label 5");
  EXPECT_EQ(t.labels()[1].color, LabelTable::defaultColor(5));
}

TEST(LabelTable, DefaultColoursOfNeighbouringValuesDiffer) {
  for (std::uint32_t v = 1; v < 64; ++v) {
    const glm::vec4 a = LabelTable::defaultColor(v), b = LabelTable::defaultColor(v + 1);
    EXPECT_GT(glm::length(glm::vec3(a) - glm::vec3(b)), 0.2f) << v;
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(a[c] >= 0.0f && a[c] <= 1.0f);
  }
}

TEST(VolumeLabels, ALabelMapIsAnIntegerOneChannelVolume) {
  auto v = std::make_shared<Volume>(glm::ivec3(2, 2, 1), VoxelType::UInt8, bytesOf({0, 1, 3, 3}));
  EXPECT_FALSE(v->isLabelMap());
  v->setLabels(std::make_shared<LabelTable>(std::vector<Label>{label(1, "a"), label(3, "b")}));
  EXPECT_TRUE(v->isLabelMap());
  EXPECT_EQ(v->distinctValues(), (std::vector<std::uint32_t>{0, 1, 3}));
  EXPECT_THROW(v->setLabels(std::make_shared<LabelTable>(std::vector<Label>{label(300, "too big")})),
               std::invalid_argument);
  Volume f(glm::ivec3(1), VoxelType::Float32, std::vector<std::byte>(4));
  EXPECT_THROW(f.setLabels(std::make_shared<LabelTable>()), std::invalid_argument);
}

TEST(VolumeChannels, InterleavedChannelsHaveTheirOwnRanges) {
  // Two RGB voxels: (10, 20, 30) and (40, 5, 60).
  Volume v(glm::ivec3(2, 1, 1), VoxelType::UInt8, 3, bytesOf({10, 20, 30, 40, 5, 60}));
  EXPECT_EQ(v.channels(), 3);
  EXPECT_EQ(v.channelRange(0), glm::dvec2(10, 40));
  EXPECT_EQ(v.channelRange(1), glm::dvec2(5, 20));
  EXPECT_EQ(v.channelRange(2), glm::dvec2(30, 60));
  EXPECT_EQ(v.valueRange(), glm::dvec2(5, 60));
  EXPECT_EQ(v.valueAt(1, 0, 0, 2), 60.0);
  EXPECT_EQ(v.valueAt(1, 0, 0), 40.0);
  EXPECT_THROW(v.valueAt(0, 0, 0, 3), std::out_of_range);
  EXPECT_THROW(Volume(glm::ivec3(2, 1, 1), VoxelType::UInt8, 3, bytesOf({1, 2, 3})), std::invalid_argument);
  EXPECT_THROW(Volume(glm::ivec3(1), VoxelType::UInt8, 9, bytesOf(std::vector<std::uint8_t>(9))),
               std::invalid_argument);
  EXPECT_THROW(v.channelRange(3), std::out_of_range);
}

}  // namespace
}  // namespace voxflow
