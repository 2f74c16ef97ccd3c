// LabelSettingsProperty: the per-label list round-trips through JSON, the
// string form that workspaces saved before it existed is read as the same
// list, and whatever does not fit (an out-of-range or mistyped value, an
// unknown key, a label named twice) is refused with a message naming the
// entry and its label, leaving the value as it was. Its edits keep only what
// differs from the table. How the list meets a volume's table:
// processors/labels/tests/unit/test_label_styles.cpp.
#include <gmock/gmock.h>

#include "voxflow/properties/label_settings_property.h"
#include "voxflow/properties/string_property.h"

namespace voxflow {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using json = nlohmann::json;

const char* kHeart = R"([{"label": "body", "visible": false}, {"label": 3, "opacity": 0.35},
                         {"label": "myocardium", "highlight": true, "color": [0.25, 0.5, 0.75]}])";

std::string refusal(const json& value) {
  LabelSettingsProperty p("label_settings", "Label settings");
  auto err = p.fromJson(value);
  EXPECT_TRUE(p.isDefault()) << "a refused value changed the property";
  return err.value_or("");
}

Label label(std::uint32_t value, const char* name, glm::vec3 rgb, bool visible = true) {
  Label l;
  l.value = value;
  l.name = name;
  l.color = glm::vec4(rgb, 1.0f);
  l.visible = visible;
  return l;
}

TEST(LabelSettingsProperty, TheListRoundTripsThroughJson) {
  LabelSettingsProperty p("label_settings", "Label settings");
  EXPECT_EQ(p.toJson(), json::array());
  EXPECT_EQ(p.typeName(), "label_settings");
  ASSERT_FALSE(p.fromJson(json::parse(kHeart)));
  const auto& e = p.get().entries();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(std::get<std::string>(e[0].label), "body");
  EXPECT_EQ(e[0].visible, false);
  EXPECT_FALSE(e[0].opacity);
  EXPECT_EQ(std::get<std::uint32_t>(e[1].label), 3u);
  EXPECT_EQ(e[1].opacity, 0.35f);
  EXPECT_EQ(e[2].highlight, true);
  EXPECT_EQ(e[2].color, glm::vec3(0.25f, 0.5f, 0.75f));
  // Written back as given: only the keys set, floats as written (0.35, not
  // 0.3499999940395355), in the entries' order.
  EXPECT_EQ(p.toJson(), json::parse(kHeart));
  LabelSettingsProperty q("label_settings", "Label settings");
  ASSERT_FALSE(q.fromJson(p.toJson()));
  EXPECT_EQ(q.get(), p.get());
  // A link carries the list to another label settings property, not to a string.
  LabelSettingsProperty linked("label_settings", "Label settings");
  EXPECT_TRUE(linked.canLinkTo(p));
  linked.copyValueFrom(p);
  EXPECT_EQ(linked.get(), p.get());
  StringProperty text("label_settings", "Label settings (JSON list)", "");
  EXPECT_FALSE(p.canLinkTo(text));
}

TEST(LabelSettingsProperty, TheOldStringFormIsTheSameList) {
  // What a workspace saved while label_settings was a string property holds.
  LabelSettingsProperty fromText("label_settings", "Label settings");
  ASSERT_FALSE(fromText.fromJson(json(std::string(kHeart))));
  LabelSettingsProperty fromList("label_settings", "Label settings");
  ASSERT_FALSE(fromList.fromJson(json::parse(kHeart)));
  EXPECT_EQ(fromText.get(), fromList.get());
  EXPECT_EQ(fromText.toJson(), json::parse(kHeart)) << "saved again as the list";
  // The string property's default, blank text, is no change at all.
  for (const char* blank : {"", "  \n"}) {
    ASSERT_FALSE(fromText.fromJson(json(blank)));
    EXPECT_TRUE(fromText.get().empty());
    EXPECT_TRUE(fromText.isDefault());
  }
  // Text that is no JSON list is refused like the list itself would be.
  EXPECT_THAT(refusal(json("[{")), AllOf(HasSubstr("not JSON"), HasSubstr("[{")));
  EXPECT_THAT(refusal(json(R"({"label": 1})")), HasSubstr("expected a list"));
  EXPECT_THAT(refusal(json(R"([{"label": 2, "opacity": 7}])")), AllOf(HasSubstr("entry 0 (label 2)"), HasSubstr("opacity")));
}

TEST(LabelSettingsProperty, TheCommandLineSetsTheList) {
  // `--set crisp.label_settings=...` text: the list, the old quoted string, or nothing.
  LabelSettingsProperty p("label_settings", "Label settings");
  ASSERT_FALSE(p.setFromString(R"([{"label": 2, "visible": false}])"));
  ASSERT_EQ(p.get().entries().size(), 1u);
  EXPECT_EQ(p.get().entries()[0].visible, false);
  ASSERT_FALSE(p.setFromString(R"("[{\"label\": \"lung\", \"opacity\": 0.5}]")"));
  EXPECT_EQ(std::get<std::string>(p.get().entries()[0].label), "lung");
  ASSERT_FALSE(p.setFromString(""));
  EXPECT_TRUE(p.get().empty());
  auto err = p.setFromString(R"([{"label": 4, "opacity": -1}])");
  ASSERT_TRUE(err);
  EXPECT_THAT(*err, AllOf(HasSubstr("label 4"), HasSubstr("\"opacity\" must lie in 0..1")));
}

TEST(LabelSettingsProperty, BadValuesAreRefusedNamingTheLabel) {
  EXPECT_EQ(refusal(json::parse(R"([{"label": 1}, {"label": 3, "opacity": 1.5}])")),
            "entry 1 (label 3): \"opacity\" must lie in 0..1, got 1.5");
  EXPECT_EQ(refusal(json::parse(R"([{"label": "lung", "visible": 0}])")),
            "entry 0 (label \"lung\"): \"visible\" must be true or false, got 0");
  EXPECT_THAT(refusal(json::parse(R"([{"label": 5, "highlight": "yes"}])")),
              AllOf(HasSubstr("label 5"), HasSubstr("\"highlight\" must be true or false")));
  EXPECT_THAT(refusal(json::parse(R"([{"label": 6, "opacity": "half"}])")),
              AllOf(HasSubstr("label 6"), HasSubstr("must be a number in 0..1")));
  EXPECT_THAT(refusal(json::parse(R"([{"label": 7, "color": [1, 0]}])")),
              AllOf(HasSubstr("label 7"), HasSubstr("\"color\" must be [r, g, b]")));
  EXPECT_THAT(refusal(json::parse(R"([{"label": 7, "color": [1, 2, 0]}])")),
              AllOf(HasSubstr("label 7"), HasSubstr("components must lie in 0..1")));
  // An alpha would seem to make the label see-through; opacity does that.
  EXPECT_THAT(refusal(json::parse(R"([{"label": 8, "color": [1, 0, 0, 0.5]}])")),
              AllOf(HasSubstr("label 8"), HasSubstr("alpha 0.5"), HasSubstr("\"opacity\"")));
  EXPECT_THAT(refusal(json::parse(R"([{"label": 8, "color": "red"}])")), HasSubstr("\"#rrggbb\""));
  // The label itself: a value that is no label value, or nothing at all.
  EXPECT_THAT(refusal(json::parse(R"([{"label": -1, "visible": false}])")),
              AllOf(HasSubstr("entry 0 (label -1)"), HasSubstr("must be a label value")));
  EXPECT_THAT(refusal(json::parse(R"([{"label": 2.5}])")), HasSubstr("must be a label value"));
  EXPECT_THAT(refusal(json::parse(R"([{"label": 4294967296}])")), HasSubstr("must be a label value"));
  EXPECT_THAT(refusal(json::parse(R"([{"label": ""}])")), HasSubstr("empty name"));
  EXPECT_EQ(refusal(json::parse(R"([{"visible": false}])")),
            "entry 0: expected an object with \"label\" (a label value or name), got {\"visible\":false}");
  EXPECT_THAT(refusal(json::parse(R"([3])")), HasSubstr("expected an object with \"label\""));
  EXPECT_THAT(refusal(json(12)), HasSubstr("expected a list of {\"label\": value or name, ...}, got an integer"));
  // One label in two entries: which one would win is a guess.
  EXPECT_EQ(refusal(json::parse(R"([{"label": 2, "visible": false}, {"label": 1}, {"label": 2, "opacity": 0.5}])")),
            "entry 2 (label 2): the label is also set by entry 0; give each label one entry");
  EXPECT_THAT(refusal(json::parse(R"([{"label": "lung"}, {"label": "lung"}])")), HasSubstr("also set by entry 0"));
}

TEST(LabelSettingsProperty, UnknownKeysAreRefused) {
  EXPECT_EQ(refusal(json::parse(R"([{"label": 3, "visibel": false}])")),
            "entry 0 (label 3): unknown key \"visibel\" (known: label, layer, visible, opacity, highlight, color)");
  EXPECT_THAT(refusal(json::parse(R"([{"label": "liver", "alpha": 0.5}])")),
              AllOf(HasSubstr("label \"liver\""), HasSubstr("unknown key \"alpha\"")));
  LabelSettingsProperty p("label_settings", "Label settings");
  EXPECT_EQ(p.describe()["keys"], json({"label", "layer", "visible", "opacity", "highlight", "color"}));
}

TEST(LabelSettingsProperty, ALayerPicksAValueOfALabelMapOfSeveralLayers) {
  LabelSettingsProperty p("label_settings", "Label settings");
  const json list = json::parse(R"([{"label": 1, "layer": 1, "visible": false}, {"label": 1, "opacity": 0.5}])");
  ASSERT_FALSE(p.fromJson(list).has_value());
  EXPECT_EQ(p.toJson(), list);  // the same value in two layers is two labels, not one named twice
  Label tumour;
  tumour.value = 1;
  tumour.layer = 1;
  EXPECT_FALSE(p.get().find(tumour)->visible.value_or(true));
  EXPECT_EQ(refusal(json::parse(R"([{"label": 1, "layer": 8}])")),
            "entry 0 (label 1): \"layer\" must be a layer number from 0 to 7, got 8");
  EXPECT_THAT(refusal(json::parse(R"([{"label": 1, "layer": "one"}])")), HasSubstr("\"layer\" must be a layer number"));
}

TEST(LabelSettingsProperty, ColoursAlsoAsHexAndOpaqueRgba) {
  LabelSettingsProperty p("label_settings", "Label settings");
  ASSERT_FALSE(p.fromJson(json::parse(R"([{"label": 1, "color": "#ff8000"}, {"label": 2, "color": [0, 1, 0, 1]}])")));
  EXPECT_EQ(p.get().entries()[0].color, glm::vec3(1.0f, 128.0f / 255.0f, 0.0f));
  EXPECT_EQ(p.get().entries()[1].color, glm::vec3(0, 1, 0));
  EXPECT_EQ(p.toJson()[1]["color"], json({0, 1, 0}));
}

TEST(LabelSettingsProperty, EditsKeepOnlyWhatDiffersFromTheTable) {
  const Label liver = label(1, "liver", {1, 0, 0});
  const Label lung = label(2, "lung", {0, 1, 0});
  const Label hidden = label(5, "marker", {0, 0, 1}, false);
  LabelSettings s;
  // A label no entry is about gets one naming it by value.
  s = s.edited(liver, [](LabelOverride& o) { o.visible = false; });
  EXPECT_EQ(s.toJson(), json::parse(R"([{"label": 1, "visible": false}])"));
  s = s.edited(lung, [](LabelOverride& o) { o.opacity = 0.5f; });
  EXPECT_EQ(s.toJson(), json::parse(R"([{"label": 1, "visible": false}, {"label": 2, "opacity": 0.5}])"));
  // An entry that names the label by name is edited where it is.
  // An entry that names the label by name is edited where it is.
  LabelSettings byName;
  ASSERT_FALSE(LabelSettings::fromJson(json::parse(R"([{"label": "lung", "opacity": 0.5}])"), byName));
  byName = byName.edited(lung, [](LabelOverride& o) { o.highlight = true; });
  EXPECT_EQ(byName.toJson(), json::parse(R"([{"label": "lung", "opacity": 0.5, "highlight": true}])"));
  // Back to what the table says: the key goes, then the entry.
  byName = byName.edited(lung, [](LabelOverride& o) { o.opacity = 1.0f; });
  EXPECT_EQ(byName.toJson(), json::parse(R"([{"label": "lung", "highlight": true}])"));
  byName = byName.edited(lung, [](LabelOverride& o) { o.highlight = false; });
  EXPECT_TRUE(byName.empty());
  // The table's own visibility and colour are what an override is measured by.
  LabelSettings shown = LabelSettings().edited(hidden, [](LabelOverride& o) { o.visible = true; });
  EXPECT_EQ(shown.toJson(), json::parse(R"([{"label": 5, "visible": true}])"));
  EXPECT_TRUE(shown.edited(hidden, [](LabelOverride& o) { o.visible = false; }).empty());
  EXPECT_TRUE(LabelSettings().edited(lung, [](LabelOverride& o) { o.color = glm::vec3(0, 1, 0); }).empty());
  EXPECT_EQ(shown.find(hidden), &shown.entries()[0]);
  EXPECT_EQ(shown.find(lung), nullptr);
}

TEST(LabelSettingsProperty, TheAvailableLabelsAreNeitherSavedNorAChange) {
  LabelSettingsProperty p("label_settings", "Label settings");
  EXPECT_EQ(p.available(), nullptr);
  auto table = std::make_shared<const LabelTable>(std::vector<Label>{label(1, "liver", {1, 0, 0})});
  p.setAvailable(table);
  EXPECT_EQ(p.available(), table);
  EXPECT_TRUE(p.isDefault());
  EXPECT_EQ(p.toJson(), json::array());
}

}  // namespace
}  // namespace voxflow
