// Floats are written as the shortest decimal that reads back as the same
// float: 0.2 is saved as 0.2, not 0.20000000298023224, and nothing is lost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "voxflow/properties/camera.h"
#include "voxflow/properties/json_glm.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/shortest_float.h"
#include "voxflow/properties/transfer_function.h"

namespace voxflow {
namespace {

TEST(ShortestNumbers, AFloatPrintsAsItsShortestDecimal) {
  EXPECT_EQ(nlohmann::json(shortestDouble(0.2f)).dump(), "0.2");
  EXPECT_EQ(nlohmann::json(shortestDouble(1.0f / 3.0f)).dump(), "0.33333334");
  EXPECT_EQ(nlohmann::json(shortestDouble(100.0f)).dump(), "100.0");
  EXPECT_EQ(nlohmann::json(shortestDouble(-7.25e-8f)).dump(), "-7.25e-08");
}

TEST(ShortestNumbers, EveryFloatReadsBackExactly) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::uint32_t> bits;
  for (int i = 0; i < 100000; ++i) {
    std::uint32_t b = bits(rng);
    float f;
    std::memcpy(&f, &b, sizeof f);
    if (!std::isfinite(f)) continue;
    const nlohmann::json j = nlohmann::json::parse(nlohmann::json(shortestDouble(f)).dump());
    EXPECT_EQ(j.get<float>(), f) << b;
  }
}

TEST(ShortestNumbers, PropertiesCamerasAndTransferFunctionsSaveShortNumbers) {
  FloatProperty opacity("opacity", "Opacity", 0.2f, 0.0f, 1.0f);
  EXPECT_EQ(opacity.toJson().dump(), "0.2");
  EXPECT_EQ(opacity.describe()["min"].dump(), "0.0");
  Vec3Property spacing("spacing", "Spacing", glm::vec3(0.1f, 0.7f, 1.3f), glm::vec3(0.0f), glm::vec3(10.0f));
  EXPECT_EQ(spacing.toJson().dump(), "[0.1,0.7,1.3]");
  Camera c;
  c.eye = glm::vec3(0.1f, 0.2f, 0.3f);
  c.fovY = 33.3f;
  const std::string camera = nlohmann::json(c).dump();
  EXPECT_NE(camera.find("[0.1,0.2,0.3]"), std::string::npos) << camera;
  EXPECT_NE(camera.find("33.3"), std::string::npos) << camera;
  EXPECT_EQ(camera.find("0000000"), std::string::npos) << camera;
  TransferFunction tf;
  tf.addKey({0.3f, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f)});
  const std::string tfText = nlohmann::json(tf).dump();
  EXPECT_EQ(tfText.find("0000000"), std::string::npos) << tfText;
}

}  // namespace
}  // namespace voxflow
