// Numbers read from JSON are refused when they do not fit, never wrapped,
// truncated or made infinite: properties, vectors, colours, transfer
// functions, cameras and the workspace version (issue 14, class 6).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_processors.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/json_number.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/transfer_function_property.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;
using json = nlohmann::json;

namespace {

bool contains(const std::optional<std::string>& error, const std::string& text) {
  return error && error->find(text) != std::string::npos;
}

}  // namespace

TEST(StrictNumbers, IntegersThatWrapAreRefused) {
  int v = 7;
  // 4294967312 = 2^32 + 16: get<int>() made it 16.
  EXPECT_TRUE(contains(numberFromJson<int>(json(4294967312ull), v), "4294967312 does not fit"));
  EXPECT_TRUE(contains(numberFromJson<int>(json(-4294967312ll), v), "-4294967312 does not fit"));
  EXPECT_TRUE(contains(numberFromJson<int>(json::parse("18446744073709551615"), v), "does not fit"));
  EXPECT_TRUE(contains(numberFromJson<int>(json(3e9), v), "does not fit"));
  EXPECT_EQ(v, 7) << "a refused value leaves the target unchanged";
  EXPECT_FALSE(numberFromJson<int>(json(2147483647), v));
  EXPECT_EQ(v, 2147483647);
  EXPECT_FALSE(numberFromJson<int>(json(-2147483648ll), v));
  EXPECT_EQ(v, std::numeric_limits<int>::min());
  EXPECT_FALSE(numberFromJson<int>(json(12.0), v)) << "a float without a fraction is an integer";
  EXPECT_EQ(v, 12);
}

TEST(StrictNumbers, FractionsAreNotTruncated) {
  int v = 0;
  EXPECT_TRUE(contains(numberFromJson<int>(json(2.5), v), "expected an integer, got 2.5"));
  std::uint64_t u = 0;
  EXPECT_TRUE(contains(numberFromJson<std::uint64_t>(json(-1), u), "does not fit"));
  EXPECT_TRUE(contains(numberFromJson<std::uint64_t>(json(1.8446744073709552e19), u), "does not fit"))
      << "2^64 is one past the largest uint64";
}

TEST(StrictNumbers, FloatsThatOverflowAreRefused) {
  float f = 1.0f;
  EXPECT_TRUE(contains(numberFromJson<float>(json(1e39), f), "does not fit"));
  EXPECT_TRUE(contains(numberFromJson<float>(json(-1e39), f), "does not fit"));
  EXPECT_EQ(f, 1.0f);
  EXPECT_FALSE(numberFromJson<float>(json(3e38), f));
  EXPECT_TRUE(std::isfinite(f));
  EXPECT_TRUE(contains(numberFromJson<float>(json("1"), f), "expected a number, got a string"));
}

TEST(StrictNumbers, IntPropertyNamesItsRangeNotAWrappedValue) {
  IntProperty size{"phantom_size", "Phantom size", 128, 16, 512};
  auto err = size.fromJson(json(4294967312ull));
  ASSERT_TRUE(err);
  EXPECT_EQ(*err, "4294967312 is outside the range 16 to 512");
  EXPECT_EQ(size.get(), 128);
  // The same through --set text.
  EXPECT_TRUE(contains(size.setFromString("4294967312"), "outside the range 16 to 512"));
  EXPECT_EQ(size.get(), 128);
  EXPECT_FALSE(size.fromJson(json(256)));
  EXPECT_EQ(size.get(), 256);
}

TEST(StrictNumbers, IntVectorsRefuseFractionsAndWraps) {
  IVec2Property size{"size", "Size", {512, 512}, {1, 1}, {32768, 32768}};
  EXPECT_TRUE(contains(size.fromJson(json::array({640.5, 480})), "element 0"));
  EXPECT_TRUE(contains(size.fromJson(json::array({640.5, 480})), "expected an integer, got 640.5"));
  EXPECT_TRUE(contains(size.setFromString("4294967360,64"), "4294967360 is outside the range 1 to 32768"));
  EXPECT_EQ(size.get(), glm::ivec2(512, 512));
  EXPECT_FALSE(size.setFromString("640,480"));
  EXPECT_EQ(size.get(), glm::ivec2(640, 480));
}

TEST(StrictNumbers, FloatVectorsRefuseInfinity) {
  Vec3Property spacing{"spacing", "Spacing", {1, 1, 1}, {1e-4f, 1e-4f, 1e-4f}, {1e4f, 1e4f, 1e4f}};
  EXPECT_TRUE(contains(spacing.fromJson(json::array({1, 1, 1e39})), "element 2"));
  EXPECT_EQ(spacing.get(), glm::vec3(1.0f));
}

TEST(StrictNumbers, NaNNeverEntersAProperty) {
  FloatProperty f{"f", "F", 0.5f, 0.0f, 1.0f};
  f.set(std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(f.get(), 0.5f) << "a NaN set keeps the value";
  Vec2Property v{"v", "V", {0.25f, 0.75f}, {0.0f, 0.0f}, {1.0f, 1.0f}};
  v.set({std::numeric_limits<float>::quiet_NaN(), 0.5f});
  EXPECT_EQ(v.get(), glm::vec2(0.25f, 0.5f));
  ColorProperty c{"c", "C", glm::vec4(0.1f, 0.2f, 0.3f, 1.0f)};
  c.set(glm::vec4(std::numeric_limits<float>::quiet_NaN(), 1.0f, 1.0f, 1.0f));
  EXPECT_EQ(c.get(), glm::vec4(0.1f, 1.0f, 1.0f, 1.0f));
}

TEST(StrictNumbers, ColoursOutOfRangeOrOverflowingAreRefused) {
  ColorProperty c{"c", "C", glm::vec4(1.0f)};
  EXPECT_TRUE(contains(c.fromJson(json::array({1e30, 0, 0, 1})), "0..1"));
  EXPECT_TRUE(contains(c.fromJson(json::array({1e39, 0, 0, 1})), "does not fit"));
  EXPECT_EQ(c.get(), glm::vec4(1.0f));
}

TEST(StrictNumbers, TransferFunctionColoursAndPositionsAreChecked) {
  TransferFunctionProperty tf{"tf", "TF", TransferFunction::preset("grayscale")};
  const auto before = tf.get();
  EXPECT_TRUE(contains(tf.fromJson(json::parse(R"([{"pos": 0, "color": [1e30, 0, 0, 1]}])")),
                       "key 0: colour component 0: 1e+30 is outside the range 0 to 1"));
  EXPECT_TRUE(contains(tf.fromJson(json::parse(R"([{"pos": 0, "color": [0, 0, 0]}, {"pos": 1e39, "color": [1, 1, 1]}])")),
                       "key 1: position"));
  EXPECT_TRUE(contains(tf.fromJson(json::parse(R"([{"pos": 0.5}])")), "key 0"));
  EXPECT_EQ(tf.get(), before);
  EXPECT_FALSE(tf.fromJson(json::parse(R"([{"pos": 0, "color": [0, 0, 0]}, {"pos": 1, "color": [1, 0.5, 0, 0.5]}])")));
  EXPECT_EQ(tf.get().keys().size(), 2u);
}

TEST(StrictNumbers, CameraFarAwayIsNamedAsSuch) {
  CameraProperty cam{"camera", "Camera"};
  const Camera before = cam.get();
  // 1e30 used to be reported as "up vector is parallel to the view direction".
  auto err = cam.fromJson(json::parse(R"({"eye": [0, 0, 1e30], "center": [0, 0, 0], "up": [0, 1, 0]})"));
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("camera eye"), std::string::npos) << *err;
  EXPECT_NE(err->find("out of reach"), std::string::npos) << *err;
  EXPECT_EQ(err->find("parallel"), std::string::npos) << *err;
  EXPECT_TRUE(contains(cam.fromJson(json::parse(R"({"eye": [0, 0, 1e39]})")), "\"eye\": element 2"));
  EXPECT_TRUE(contains(cam.fromJson(json::parse(R"({"fov": 1e39})")), "\"fov\""));
  EXPECT_TRUE(contains(cam.fromJson(json::parse(R"({"far": 1e30})")), "far plane"));
  EXPECT_EQ(cam.get(), before);
  EXPECT_FALSE(cam.fromJson(json::parse(R"({"eye": [0, 0, 900], "center": [0, 0, 0], "up": [0, 1, 0]})")));
  EXPECT_EQ(cam.get().eye, glm::vec3(0, 0, 900));
}

TEST(StrictNumbers, AWorkspaceVersionThatWrapsIsFromTheFuture) {
  ProcessorRegistry registry;
  test::registerTestProcessors(registry);
  // 4294967297 = 2^32 + 1 read as 1 before.
  auto w = workspaceFromText(R"({"format": "voxflow-workspace", "version": 4294967297, "processors": []})", registry);
  ASSERT_EQ(w.problems.size(), 1u);
  EXPECT_NE(w.problems[0].toString().find("version 4294967297 was written by a newer Voxflow"), std::string::npos)
      << w.problems[0].toString();
  auto negative = workspaceFromText(R"({"format": "voxflow-workspace", "version": -4294967295})", registry);
  ASSERT_EQ(negative.problems.size(), 1u);
  EXPECT_NE(negative.problems[0].toString().find("version -4294967295 is not a workspace version"), std::string::npos)
      << negative.problems[0].toString();
  auto huge = workspaceFromText(R"({"format": "voxflow-workspace", "version": 18446744073709551615})", registry);
  ASSERT_EQ(huge.problems.size(), 1u);
  EXPECT_NE(huge.problems[0].toString().find("newer"), std::string::npos);
}
