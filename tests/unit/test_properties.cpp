#include <gtest/gtest.h>

#include "test_processors.h"
#include "volume/volume_source/volume_source.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/file_path_property.h"
#include "voxflow/graph/network.h"
#include "voxflow/properties/transfer_function_property.h"

using namespace voxflow;

TEST(Properties, NumbersRefuseWrongTypesAndOutOfRangeValuesAndChangeNothing) {
  FloatProperty f("rate", "Rate", 2.0f, 0.5f, 8.0f);
  EXPECT_EQ(f.fromJson("fast").value(), "expected a number, got a string");
  EXPECT_EQ(f.fromJson(12.0).value(), "12 is outside the range 0.5 to 8");
  EXPECT_FLOAT_EQ(f.get(), 2.0f);
  EXPECT_FALSE(f.fromJson(4.0));
  EXPECT_FLOAT_EQ(f.get(), 4.0f);
  f.set(100.0f);  // programmatic sets clamp
  EXPECT_FLOAT_EQ(f.get(), 8.0f);
  IntProperty i("n", "N", 1, 0, 10);
  EXPECT_TRUE(i.fromJson(2.5));
  EXPECT_FALSE(i.fromJson(3));
}

TEST(Properties, VectorsCheckEveryComponent) {
  IVec2Property size("size", "Size", {512, 512}, {1, 1}, {4096, 4096});
  EXPECT_FALSE(size.fromJson({800, 600}));
  EXPECT_EQ(size.get(), glm::ivec2(800, 600));
  EXPECT_TRUE(size.fromJson({800}));
  EXPECT_TRUE(size.fromJson({0, 600}));
  EXPECT_FALSE(size.setFromString("320,240"));
  EXPECT_EQ(size.get(), glm::ivec2(320, 240));
  EXPECT_EQ(size.describe()["max"], nlohmann::json({4096, 4096}));
}

TEST(Properties, OptionsAcceptOnlyTheirIdsAndSayWhichExist) {
  OptionProperty mode("mode", "Mode", {{"dvr", "DVR"}, {"mip", "MIP"}, {"iso", "Isosurface"}}, "dvr");
  EXPECT_EQ(mode.fromJson("fancy").value(), "'fancy' is not an option (choose one of: dvr, mip, iso)");
  EXPECT_FALSE(mode.setFromString("mip"));
  EXPECT_EQ(mode.selectedIndex(), 1);
  EXPECT_EQ(mode.describe()["options"].size(), 3u);
}

TEST(Properties, ColoursParseArraysAndHex) {
  ColorProperty c("c", "C", {1, 0, 0, 1});
  EXPECT_FALSE(c.fromJson("#00ff0080"));
  EXPECT_NEAR(c.get().g, 1.0f, 1e-6);
  EXPECT_NEAR(c.get().a, 128.0f / 255.0f, 1e-6);
  EXPECT_FALSE(c.fromJson({0.1, 0.2, 0.3}));
  EXPECT_FLOAT_EQ(c.get().a, 1.0f);
  EXPECT_TRUE(c.fromJson({2, 0, 0}));
  EXPECT_TRUE(c.fromJson("red"));
}

TEST(Properties, FilePathsAreStoredRelativeToTheWorkspace) {
  FilePathProperty p("file", "File");
  SerializeContext ctx{"/data/workspaces"};
  EXPECT_FALSE(p.fromJson("../volumes/head.nii.gz", ctx));
  EXPECT_EQ(p.get(), std::filesystem::path("/data/volumes/head.nii.gz"));
  EXPECT_EQ(p.toJson(ctx), "../volumes/head.nii.gz");
  EXPECT_EQ(p.toJson(), "/data/volumes/head.nii.gz");
}

TEST(Properties, SetFromStringReadsJsonListsAndPlainText) {
  voxflow::test::NumberSource s;
  EXPECT_FALSE(s.value.setFromString("42"));
  EXPECT_EQ(s.value.get(), 42);
  EXPECT_EQ(s.value.setFromString("lots").value(), "expected a number, got a string");
  EXPECT_FALSE(s.mode.setFromString("negated"));
  EXPECT_FALSE(s.fail.setFromString("true"));
  EXPECT_TRUE(s.fail.get());
}

TEST(Properties, CameraRoundTripsAndRefusesDegenerateCameras) {
  CameraProperty cam("camera", "Camera");
  Camera c;
  c.eye = {10, 20, 30};
  c.fovY = 45;
  cam.set(c);
  CameraProperty other("camera", "Camera");
  EXPECT_FALSE(other.fromJson(cam.toJson()));
  EXPECT_EQ(other.get(), c);
  EXPECT_TRUE(other.fromJson({{"eye", {0, 0, 0}}, {"center", {0, 0, 0}}}).has_value());
  EXPECT_TRUE(other.fromJson(3).has_value());
}

TEST(Properties, TransferFunctionInterpolatesBetweenKeysAndLoadsPresets) {
  TransferFunction tf({{0.0f, {0, 0, 0, 0}}, {1.0f, {1, 1, 1, 1}}});
  EXPECT_NEAR(tf.evaluate(0.25f).r, 0.25f, 1e-6);
  EXPECT_NEAR(tf.evaluate(2.0f).a, 1.0f, 1e-6);
  TransferFunctionProperty p("tf", "TF", tf);
  EXPECT_FALSE(p.fromJson("ct-bone"));
  EXPECT_EQ(p.get(), TransferFunction::preset("ct-bone"));
  EXPECT_TRUE(p.fromJson("nonsense").has_value());
  EXPECT_TRUE(p.fromJson({{{"pos", 1.5}, {"color", {1, 0, 0, 1}}}}).has_value());
  TransferFunctionProperty q("tf", "TF", TransferFunction{});
  EXPECT_FALSE(q.fromJson(p.toJson()));
  EXPECT_EQ(q.get(), p.get());
}

TEST(Properties, AChangeInvalidatesItsOwnerAtThePropertysLevel) {
  voxflow::test::NumberSource s;
  voxflow::Network net;
  auto& src = static_cast<voxflow::test::NumberSource&>(net.add(std::make_unique<voxflow::test::NumberSource>()));
  voxflow::EvaluationContext ctx;
  src.run(ctx);
  EXPECT_TRUE(src.isValid());
  src.mode.setInvalidationLevel(InvalidationLevel::InvalidResources);
  src.mode.set("negated");
  EXPECT_EQ(src.invalidationLevel(), InvalidationLevel::InvalidResources);
}

TEST(Properties, AVisibilityRuleFollowsItsOptionAndIsDescribed) {
  OptionProperty source("source", "Source", {{"phantom", "Phantom"}, {"file", "File"}, {"raw", "Raw"}}, "phantom");
  IntProperty size("size", "Size", 64, 16, 512);
  EXPECT_TRUE(size.isVisible());  // no rule: always applies
  size.showWhen(source.isOneOf({"file", "raw"}));
  EXPECT_FALSE(size.isVisible());
  source.set("raw");
  EXPECT_TRUE(size.isVisible());
  EXPECT_EQ(size.describe()["shown_when"], "source is file or raw");
  EXPECT_THROW(source.isOneOf({"nifti"}), std::logic_error);  // a rule names options that exist
}

TEST(Properties, ChoosingAFileSelectsItsReaderButLoadingAValueDoesNot) {
  OptionProperty source("source", "Source", {{"phantom", "Phantom"}, {"file", "File"}, {"raw", "Raw"}}, "phantom");
  FilePathProperty file("file", "File");
  file.selects(source, {"file", "raw"});
  EXPECT_FALSE(file.fromJson("/data/a.nii"));  // a workspace's value: the source stays
  EXPECT_TRUE(source.is("phantom"));
  EXPECT_EQ(file.choose("/data/b.nii"), &source);  // a user's choice: the file is read
  EXPECT_TRUE(source.is("file"));
  source.set("raw");
  EXPECT_EQ(file.choose("/data/c.raw"), nullptr);  // a raw source reads files already
  EXPECT_TRUE(source.is("raw"));
}

TEST(Properties, ADataRangeBoundsTheSliderNotTheValue) {
  IntProperty step("step", "Step", 0, 0, 4095);
  EXPECT_EQ(step.sliderMax(), 4095);
  step.setDataRange(0, 6);
  EXPECT_EQ(step.sliderMin(), 0);
  EXPECT_EQ(step.sliderMax(), 6);
  EXPECT_FALSE(step.fromJson(100));  // a saved value beyond the data stays valid
  EXPECT_EQ(step.get(), 100);
  step.setDataRange(-5, 9000);  // kept inside the declared range
  EXPECT_EQ(step.sliderMin(), 0);
  EXPECT_EQ(step.sliderMax(), 4095);
}

TEST(Properties, AVolumeSourceShowsOnlyWhatItsSourceUsesAndReadsAChosenFile) {
  VolumeSource source;
  auto visible = [&](const char* id) { return source.property(id)->isVisible(); };
  EXPECT_TRUE(visible("phantom") && visible("phantom_size") && visible("file"));
  EXPECT_FALSE(visible("raw_dimensions") || visible("dicom_series") || visible("placement"));
  auto* file = dynamic_cast<FilePathProperty*>(source.property("file"));
  ASSERT_NE(file, nullptr);
  file->choose("/data/scan.nii.gz");
  EXPECT_EQ(source.property("source")->toJson(), "file");
  EXPECT_FALSE(visible("phantom") || visible("phantom_size") || visible("raw_timesteps"));
  EXPECT_TRUE(visible("dicom_series") && visible("placement") && visible("file"));
}
