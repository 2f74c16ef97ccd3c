// Label maps of several layers (overlapping segments, label_table.h): an
// organ in layer 0 and a tumour inside it in layer 1, both label 1 as
// Slicer numbers them. Every CPU consumer keeps both: the settings find a
// label by layer and value (and refuse a value two layers share without
// "layer"), the statistics count the voxels of each, LabelToMesh makes a
// closed part for each, and the slice overlay draws the tumour over the
// organ. A layer that is empty changes nothing against the one-layer map.
#include <gmock/gmock.h>

#include <cstring>
#include <map>

#include "labels/label_slice_overlay/label_slice_overlay.h"
#include "labels/label_statistics/label_statistics_table.h"
#include "labels/label_styles.h"
#include "labels/label_to_mesh/label_surfaces.h"
#include "labels/tests/label_volumes.h"
#include "labels/tests/mesh_topology.h"

namespace voxflow::test {
namespace {

using ::testing::HasSubstr;

std::uint64_t voxelsIn(const Volume& v, int layer) {
  std::uint64_t n = 0;
  const glm::ivec3 d = v.dimensions();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) n += v.valueAt(x, y, z, layer) == 1.0 ? 1 : 0;
  return n;
}

std::string settingsError(const LabelTable& table, const std::string& settings) {
  try {
    LabelStyles(table, labelSettings(settings), "X 'label_settings'");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(LabelLayers, ALabelIsKnownByItsLayerAndValue) {
  const auto v = organWithTumour();
  const LabelTable present = LabelStyles::presentLabels(*v, "x");
  ASSERT_EQ(present.size(), 2u);
  EXPECT_EQ(present.find(1, 0)->name, "organ");
  EXPECT_EQ(present.find(1, 1)->name, "tumour");
  EXPECT_EQ(present.labels().back().layer + 1, 2);  // sorted by layer: the last is in the highest

  const LabelStyles styles(present, labelSettings(R"([{"label": 1, "layer": 1, "opacity": 0.5},
                                                      {"label": "organ", "visible": false}])"),
                           "x");
  EXPECT_EQ(styles.find(1, 1)->opacity, 0.5f);
  EXPECT_TRUE(styles.find(1, 1)->visible);
  EXPECT_FALSE(styles.find(1, 0)->visible);
  EXPECT_EQ(styles.find(1, 0)->opacity, 1.0f);

  EXPECT_THAT(settingsError(present, R"([{"label": 1, "visible": false}])"),
              AllOf(HasSubstr("X 'label_settings' entry 0 (label 1)"),
                    HasSubstr("layers 0 and 1 both have a label 1 ('organ', 'tumour')"), HasSubstr("\"layer\"")));
  EXPECT_THAT(settingsError(present, R"([{"label": 1, "layer": 2, "visible": false}])"),
              AllOf(HasSubstr("no label 1 in layer 2"), HasSubstr("1 organ, 1 (layer 1) tumour")));

  // The editor's edit of a label in layer 1 writes its layer, and reads back.
  const Label& tumour = *present.find(1, 1);
  const LabelSettings edited = LabelSettings{}.edited(tumour, [](LabelOverride& o) { o.visible = false; });
  EXPECT_EQ(edited.toJson(), nlohmann::json::parse(R"([{"label": 1, "layer": 1, "visible": false}])"));
  EXPECT_FALSE(LabelStyles(present, edited, "x").find(1, 1)->visible);
  EXPECT_TRUE(LabelStyles(present, edited, "x").find(1, 0)->visible);
}

TEST(LabelLayers, AVolumeRefusesALabelInALayerItDoesNotHave) {
  auto v = std::make_shared<Volume>(glm::ivec3(2), VoxelType::UInt8, std::vector<std::byte>(8));
  try {
    v->setLabels(std::make_shared<const LabelTable>(std::vector<Label>{layerLabel(1, 1, "tumour", {1, 0, 0})}));
    ADD_FAILURE() << "a label in layer 1 of a map of one layer";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("label 1 ('tumour') is in layer 1, but the label map has 1 layer"));
  }
  // One value in two layers is two labels; twice in one layer is refused.
  EXPECT_NO_THROW(LabelTable({layerLabel(1, 0, "a", {1, 0, 0}), layerLabel(1, 1, "b", {0, 1, 0})}));
  EXPECT_THROW(LabelTable({layerLabel(1, 1, "a", {1, 0, 0}), layerLabel(1, 1, "b", {0, 1, 0})}),
               std::invalid_argument);
}

TEST(LabelLayers, StatisticsCountEachLayersVoxels) {
  const auto v = organWithTumour();
  const LabelStatisticsTable t = measureLabels(*v, LabelStyles::presentLabels(*v, "x"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.layers, 2);
  EXPECT_EQ(t.rows[0].name, "organ");
  EXPECT_EQ(t.rows[0].layer, 0);
  EXPECT_EQ(t.rows[0].voxels, voxelsIn(*v, 0));
  EXPECT_EQ(t.rows[1].name, "tumour");
  EXPECT_EQ(t.rows[1].layer, 1);
  EXPECT_EQ(t.rows[1].voxels, voxelsIn(*v, 1));
  // The tumour's box: x from centre 15.5 + 7 - 5 to + 5 (voxel centres within 5 voxels).
  EXPECT_EQ(t.rows[1].voxelMin.x, 18);
  EXPECT_EQ(t.rows[1].voxelMax.x, 27);
  EXPECT_THAT(t.csv(), HasSubstr("value,layer,name,voxels"));
  EXPECT_THAT(t.csv(), HasSubstr("\n1,1,tumour," + std::to_string(voxelsIn(*v, 1)) + ","));
  EXPECT_EQ(nlohmann::json::parse(t.json())["labels"][1]["layer"], 1);
}

TEST(LabelLayers, EachLayersLabelGetsAClosedPartOfItsOwn) {
  const auto v = organWithTumour();
  const auto surfaces = labelSurfaces(*v, LabelStyles::presentLabels(*v, "x"), 1.0f);
  ASSERT_EQ(surfaces.size(), 2u);
  EXPECT_EQ(surfaces[0].layer, 0);
  EXPECT_EQ(surfaces[0].part.name, "organ");
  EXPECT_EQ(surfaces[1].layer, 1);
  EXPECT_EQ(surfaces[1].part.name, "tumour");
  for (const LabelSurface& surface : surfaces)
    EXPECT_TRUE(topologyOf(surface.part).everyEdgeInTwoFaces && topologyOf(surface.part).euler() == 2)
        << surface.part.name;
  // The tumour's surface reaches x = 15.5 + 7 + 5 voxels, past the organ's 10:
  // made from its own layer, not from what the organ leaves of it.
  float reach = -1e9f;
  for (const glm::vec3& p : surfaces[1].part.positions) reach = std::max(reach, p.x);
  EXPECT_GT(reach, 11.0f);  // world x of model 1 is +16 (32 voxels of 1 mm, centred)
  const LabelStyles hidden(LabelStyles::presentLabels(*v, "x"),
                           labelSettings(R"([{"label": "organ", "visible": false}])"), "x");
  const Mesh mesh = labelMesh(surfaces, hidden);
  ASSERT_EQ(mesh.parts().size(), 1u);
  EXPECT_EQ(mesh.parts()[0].name, "tumour");
}

TEST(LabelLayers, TheSliceOverlayDrawsTheTumourOverTheOrgan) {
  const auto v = organWithTumour();
  const LabelStyles styles(LabelStyles::presentLabels(*v, "x"), LabelSettings{}, "x");
  SliceSettings slice;
  slice.slice = 15;  // through both centres
  const Image out = overlayLabels(*v, styles, slice, {1.0f, 0, 0.15f}, nullptr, {0, 0});
  ASSERT_EQ(out.size(), glm::ivec2(32, 32));
  // Fill opacity 1, no outline: each pixel is the top layer's colour there.
  std::map<std::string, int> seen;
  for (int row = 0; row < 32; ++row)
    for (int x = 0; x < 32; ++x) {
      const glm::vec4 c = out.color(x, row);
      const std::string what = c == glm::vec4(0.1f, 0.8f, 0.2f, 1.0f)   ? "tumour"
                               : c == glm::vec4(0.9f, 0.2f, 0.1f, 1.0f) ? "organ"
                               : c == glm::vec4(0.0f)                    ? "background"
                                                                         : "other";
      ++seen[what];
    }
  EXPECT_EQ(seen["other"], 0);
  EXPECT_GT(seen["organ"], 100);
  EXPECT_GT(seen["tumour"], 50);
  // The tumour's centre (x 22.5) is inside the organ: drawn as the tumour.
  EXPECT_EQ(out.color(22, 16), glm::vec4(0.1f, 0.8f, 0.2f, 1.0f));
}

TEST(LabelLayers, AnEmptySecondLayerChangesNothing) {
  const auto one = labelSphere(24, 8.0f);
  const auto two = layeredLabelMap(glm::ivec3(24), 2, {layerLabel(1, 0, "sphere", {0.9f, 0.2f, 0.1f})},
                                   [&](int x, int y, int z, int layer) {
                                     return layer == 0 ? static_cast<int>(one->valueAt(x, y, z)) : 0;
                                   });
  const LabelTable t1 = LabelStyles::presentLabels(*one, "x"), t2 = LabelStyles::presentLabels(*two, "x");
  EXPECT_EQ(t1, t2);
  EXPECT_EQ(measureLabels(*one, t1).rows[0].voxels, measureLabels(*two, t2).rows[0].voxels);
  const auto s1 = labelSurfaces(*one, t1, 1.0f), s2 = labelSurfaces(*two, t2, 1.0f);
  ASSERT_EQ(s1.size(), 1u);
  ASSERT_EQ(s2.size(), 1u);
  EXPECT_EQ(s1[0].part.positions, s2[0].part.positions);
  const LabelStyles st1(t1, LabelSettings{}, "x"), st2(t2, LabelSettings{}, "x");
  SliceSettings slice;
  slice.slice = 12;
  EXPECT_EQ(overlayLabels(*one, st1, slice, {0.4f, 1, 0.15f}, nullptr, {0, 0}).colors(),
            overlayLabels(*two, st2, slice, {0.4f, 1, 0.15f}, nullptr, {0, 0}).colors());
}

TEST(LabelsBeyond16Bits, Uint32LabelsAreCountedMeshedAndOverlaidAsStored) {
  // A uint32 label map: a ball of 70000 inside a ball of 4000000000.
  const glm::ivec3 d(24);
  std::vector<std::uint32_t> values(static_cast<std::size_t>(d.x) * d.y * d.z, 0);
  std::size_t i = 0, inner = 0, outer = 0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x, ++i) {
        const float r = glm::length(glm::vec3(x, y, z) - glm::vec3(11.5f));
        values[i] = r <= 4.0f ? 70000u : r <= 9.0f ? 4000000000u : 0u;
        inner += values[i] == 70000u ? 1 : 0;
        outer += values[i] == 4000000000u ? 1 : 0;
      }
  std::vector<std::byte> bytes(values.size() * 4);
  std::memcpy(bytes.data(), values.data(), bytes.size());
  auto v = std::make_shared<Volume>(d, VoxelType::UInt32, std::move(bytes));
  v->setLabels(std::make_shared<const LabelTable>(std::vector<Label>{namedLabel(70000, "core", {1, 0, 0})}));
  EXPECT_EQ(v->distinctValues(), (std::vector<std::uint32_t>{0, 70000, 4000000000u}));
  EXPECT_EQ(v->valueRange(), glm::dvec2(0.0, 4000000000.0));
  const LabelTable present = LabelStyles::presentLabels(*v, "x");
  ASSERT_EQ(present.size(), 2u);
  EXPECT_EQ(present.find(4000000000u)->name, "Label 4000000000");
  const LabelStatisticsTable t = measureLabels(*v, present);
  EXPECT_EQ(t.rows[0].voxels, inner);
  EXPECT_EQ(t.rows[1].voxels, outer);
  const auto surfaces = labelSurfaces(*v, present, 0.0f);
  ASSERT_EQ(surfaces.size(), 2u);
  EXPECT_EQ(surfaces[1].value, 4000000000u);
  for (const LabelSurface& s : surfaces) EXPECT_TRUE(topologyOf(s.part).everyEdgeInTwoFaces) << s.value;
  SliceSettings slice;
  slice.slice = 11;
  const Image out = overlayLabels(*v, LabelStyles(present, LabelSettings{}, "x"), slice, {1.0f, 0, 0.15f}, nullptr,
                                  {0, 0});
  EXPECT_EQ(out.color(11, 11), glm::vec4(1, 0, 0, 1));  // the core, in its table colour
  // A table value the voxel type cannot hold is refused as before.
  auto small = std::make_shared<Volume>(d, VoxelType::UInt16, std::vector<std::byte>(values.size() * 2));
  EXPECT_THROW(small->setLabels(std::make_shared<const LabelTable>(std::vector<Label>{namedLabel(70000, "x", {1, 0, 0})})),
               std::invalid_argument);
}

}  // namespace
}  // namespace voxflow::test
