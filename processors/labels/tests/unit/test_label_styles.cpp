// label_settings meet the table: labels are found by value or name, every
// key changes what it names, and an entry that does not fit the table (a
// label it lacks, a name two labels share, a label set twice) is an error
// naming the property and the entry rather than a silently ignored setting.
// How the list itself is read and checked: tests/unit/test_label_settings_property.cpp.
#include <gmock/gmock.h>

#include "labels/label_styles.h"
#include "labels/tests/label_volumes.h"

namespace voxflow::test {
namespace {

using ::testing::HasSubstr;

LabelTable table() {
  return LabelTable({namedLabel(1, "liver", {1, 0, 0}), namedLabel(2, "lung", {0, 1, 0}),
                     namedLabel(7, "myocardium", {0, 0, 1})});
}

std::string errorOf(const std::string& settings, const LabelTable& t = table()) {
  try {
    LabelStyles(t, labelSettings(settings), "X 'label_settings'");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(LabelStyles, EmptySettingsKeepTheTable) {
  for (const char* s : {R"("")", R"("  ")", "[]"}) {
    const LabelStyles styles(table(), labelSettings(s), "x");
    ASSERT_EQ(styles.styles().size(), 3u);
    EXPECT_EQ(styles.find(2)->name, "lung");
    EXPECT_EQ(styles.find(2)->color, glm::vec3(0, 1, 0));
    EXPECT_TRUE(styles.find(7)->visible);
    EXPECT_EQ(styles.find(7)->opacity, 1.0f);
    EXPECT_FALSE(styles.anyHighlighted());
    EXPECT_EQ(styles.find(3), nullptr);
    EXPECT_EQ(styles.maxValue(), 7u);
  }
}

TEST(LabelStyles, SettingsByValueAndByName) {
  const LabelStyles styles(table(),
                           labelSettings(R"([{"label": 2, "visible": false}, {"label": "myocardium", "opacity": 0.5,
                                             "highlight": true, "color": [0.25, 0.5, 0.75]}])"),
                           "x");
  EXPECT_FALSE(styles.find(2)->visible);
  EXPECT_EQ(styles.find(7)->opacity, 0.5f);
  EXPECT_TRUE(styles.find(7)->highlight);
  EXPECT_EQ(styles.find(7)->color, glm::vec3(0.25f, 0.5f, 0.75f));
  EXPECT_TRUE(styles.find(1)->visible);
  // Focus and context: the highlighted label keeps its opacity, the others
  // are scaled, a hidden one is 0.
  EXPECT_TRUE(styles.anyHighlighted());
  EXPECT_FLOAT_EQ(styles.effectiveOpacity(*styles.find(7), 0.2f), 0.5f);
  EXPECT_FLOAT_EQ(styles.effectiveOpacity(*styles.find(1), 0.2f), 0.2f);
  EXPECT_EQ(styles.effectiveOpacity(*styles.find(2), 0.2f), 0.0f);
}

TEST(LabelStyles, WhatDoesNotFitTheTableIsAnErrorNamingTheEntry) {
  EXPECT_THAT(errorOf(R"([{"label": "spleen", "visible": false}])"),
              AllOf(HasSubstr("X 'label_settings' entry 0 (label \"spleen\")"), HasSubstr("no label \"spleen\""),
                    HasSubstr("2 lung")));
  EXPECT_THAT(errorOf(R"([{"label": 1, "visible": false}, {"label": 9, "visible": false}])"),
              AllOf(HasSubstr("entry 1 (label 9)"), HasSubstr("no label 9")));
  // One label set twice, by its name and by its value: neither may win quietly.
  EXPECT_THAT(errorOf(R"([{"label": "lung", "visible": false}, {"label": 2, "visible": true}])"),
              AllOf(HasSubstr("entry 1 (label 2)"), HasSubstr("also set by entry 0")));
  // A name that two labels share names neither.
  const LabelTable twins({namedLabel(1, "vessel", {1, 0, 0}), namedLabel(4, "vessel", {0, 1, 0})});
  EXPECT_THAT(errorOf(R"([{"label": "vessel", "opacity": 0.5}])", twins),
              AllOf(HasSubstr("shared by labels 1 and 4"), HasSubstr("give the value")));
  EXPECT_EQ(errorOf(R"([{"label": 4, "opacity": 0.5}])", twins), "");
}

TEST(LabelStyles, PresentLabelsCoverTheTableAndEveryValueStored) {
  // Values 0, 1 and 5 stored; the table names 1 and 2. 5 gets a default
  // name and colour, 2 stays (a step may lack it), 0 is background.
  const auto v = labelMap({4, 1, 1}, glm::vec3(1.0f), {namedLabel(1, "a", {1, 0, 0}), namedLabel(2, "b", {0, 1, 0})},
                          [](int x, int, int) { return x == 0 ? 0 : x == 1 ? 1 : 5; });
  const LabelTable present = LabelStyles::presentLabels(*v, "x");
  ASSERT_EQ(present.size(), 3u);
  EXPECT_EQ(present.labels()[0].name, "a");
  EXPECT_EQ(present.labels()[1].name, "b");
  EXPECT_EQ(present.labels()[2].name, "Label 5");
  EXPECT_EQ(present.labels()[2].color, LabelTable::defaultColor(5));
  // Intensities are refused.
  const Volume plain({2, 1, 1}, VoxelType::UInt8, std::vector<std::byte>(2));
  EXPECT_THROW(LabelStyles::presentLabels(plain, "x"), std::runtime_error);
}

}  // namespace
}  // namespace voxflow::test
