// Volume, VolumeSequence and VoxelType: construction checks, value access,
// value range and the default model-to-world placement.
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "voxflow/data/volume.h"
#include "voxflow/data/volume_sequence.h"
#include "voxflow/data/voxel_type.h"

namespace voxflow {
namespace {

template <typename T>
std::vector<std::byte> bytesOf(const std::vector<T>& values) {
  std::vector<std::byte> out(values.size() * sizeof(T));
  std::memcpy(out.data(), values.data(), out.size());
  return out;
}

std::shared_ptr<const Volume> tiny(glm::ivec3 dims, VoxelType type = VoxelType::UInt8) {
  return std::make_shared<const Volume>(
      dims, type, std::vector<std::byte>(static_cast<std::size_t>(dims.x) * dims.y * dims.z * voxelSize(type)));
}

TEST(VoxelType, NamesRoundTrip) {
  for (VoxelType t : {VoxelType::UInt8, VoxelType::Int16, VoxelType::UInt16, VoxelType::Float32, VoxelType::UInt32}) {
    ASSERT_TRUE(voxelTypeFromName(voxelTypeName(t)).has_value());
    EXPECT_EQ(*voxelTypeFromName(voxelTypeName(t)), t);
  }
  EXPECT_EQ(voxelTypeName(VoxelType::Int16), "int16");
  EXPECT_EQ(voxelTypeName(VoxelType::Float32), "float32");
  EXPECT_FALSE(voxelTypeFromName("int32").has_value());
  EXPECT_FALSE(voxelTypeFromName("UInt8").has_value());  // names are lower case
  EXPECT_EQ(voxelSize(VoxelType::UInt16), 2u);
  EXPECT_EQ(voxelTypeName(VoxelType::UInt32), "uint32");
  EXPECT_EQ(voxelSize(VoxelType::UInt32), 4u);
}

TEST(Volume, RejectsWrongByteCountAndDimensions) {
  EXPECT_THROW(Volume({2, 2, 2}, VoxelType::Int16, std::vector<std::byte>(15)), std::invalid_argument);
  EXPECT_THROW(Volume({2, 2, 2}, VoxelType::Int16, std::vector<std::byte>(17)), std::invalid_argument);
  EXPECT_NO_THROW(Volume({2, 2, 2}, VoxelType::Int16, std::vector<std::byte>(16)));
  EXPECT_THROW(Volume({0, 2, 2}, VoxelType::UInt8, {}), std::invalid_argument);
  EXPECT_THROW(Volume({-1, 2, 2}, VoxelType::UInt8, std::vector<std::byte>(4)), std::invalid_argument);
  EXPECT_THROW(Volume({1, 1, 1}, VoxelType::UInt8, std::vector<std::byte>(1), glm::vec3(1, 0, 1)),
               std::invalid_argument);
  try {
    Volume({4, 4, 4}, VoxelType::Float32, std::vector<std::byte>(10));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("4x4x4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("256"), std::string::npos) << e.what();
  }
}

TEST(Volume, ValueAtIsXFastestAndTyped) {
  // value = x + 10 y + 100 z, negative for odd z to exercise the sign.
  const glm::ivec3 d(3, 4, 5);
  std::vector<std::int16_t> v;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) v.push_back(static_cast<std::int16_t>((z % 2 ? -1 : 1) * (x + 10 * y + 100 * z)));
  const Volume vol(d, VoxelType::Int16, bytesOf(v), glm::vec3(0.5f, 1.0f, 2.0f));
  EXPECT_EQ(vol.dimensions(), d);
  EXPECT_EQ(vol.voxelCount(), 60u);
  EXPECT_EQ(vol.bytes().size(), 120u);
  EXPECT_EQ(vol.valueAt(2, 0, 0), 2.0);
  EXPECT_EQ(vol.valueAt(0, 3, 0), 30.0);
  EXPECT_EQ(vol.valueAt(2, 3, 4), 432.0);
  EXPECT_EQ(vol.valueAt(1, 2, 3), -321.0);
  EXPECT_EQ(vol.valueRange(), glm::dvec2(-332.0, 432.0));
  EXPECT_FLOAT_EQ(vol.normalizedAt(1, 2, 3), static_cast<float>((-321.0 + 332.0) / 764.0));
  EXPECT_THROW(vol.valueAt(3, 0, 0), std::out_of_range);
  EXPECT_THROW(vol.valueAt(0, -1, 0), std::out_of_range);
  EXPECT_THROW(vol.valueAt(0, 0, 5), std::out_of_range);
}

TEST(Volume, ValueRangeOfEachType) {
  const Volume u8({4, 1, 1}, VoxelType::UInt8, bytesOf(std::vector<std::uint8_t>{7, 255, 3, 9}));
  EXPECT_EQ(u8.valueRange(), glm::dvec2(3.0, 255.0));
  const Volume u16({3, 1, 1}, VoxelType::UInt16, bytesOf(std::vector<std::uint16_t>{65535, 1000, 40000}));
  EXPECT_EQ(u16.valueRange(), glm::dvec2(1000.0, 65535.0));
  const Volume u32({3, 1, 1}, VoxelType::UInt32, bytesOf(std::vector<std::uint32_t>{4294967295u, 70000, 65536}));
  EXPECT_EQ(u32.valueRange(), glm::dvec2(65536.0, 4294967295.0));
  EXPECT_EQ(u32.valueAt(1, 0, 0), 70000.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const Volume f({5, 1, 1}, VoxelType::Float32, bytesOf(std::vector<float>{nan, -2.5f, inf, 4.25f, 0.0f}));
  EXPECT_EQ(f.valueRange(), glm::dvec2(-2.5, 4.25)) << "non-finite values must not enter the range";
  EXPECT_TRUE(std::isnan(f.valueAt(0, 0, 0)));
  // A large volume (more than one internal chunk, odd size) still finds the extremes.
  std::vector<std::uint8_t> big(100003, 50);
  big[4096] = 2;
  big[100002] = 201;
  const Volume b({100003, 1, 1}, VoxelType::UInt8, bytesOf(big));
  EXPECT_EQ(b.valueRange(), glm::dvec2(2.0, 201.0));
  // Constant volume: normalised values are 0, not NaN.
  const Volume c({2, 1, 1}, VoxelType::UInt8, bytesOf(std::vector<std::uint8_t>{5, 5}));
  EXPECT_EQ(c.normalizedAt(1, 0, 0), 0.0f);
}

TEST(Volume, DefaultModelToWorldScalesToExtentAndCentres) {
  const Volume vol({10, 20, 5}, VoxelType::UInt8, std::vector<std::byte>(1000), glm::vec3(0.5f, 1.0f, 3.0f));
  EXPECT_EQ(vol.worldExtent(), glm::vec3(5.0f, 20.0f, 15.0f));
  const glm::mat4 m = vol.modelToWorld();
  const auto at = [&](glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1.0f)); };
  EXPECT_NEAR(glm::length(at({0.5f, 0.5f, 0.5f})), 0.0f, 1e-6f);
  const glm::vec3 lo = at({0, 0, 0}), hi = at({1, 1, 1});
  EXPECT_NEAR(lo.x, -2.5f, 1e-5f);
  EXPECT_NEAR(lo.y, -10.0f, 1e-5f);
  EXPECT_NEAR(lo.z, -7.5f, 1e-5f);
  EXPECT_NEAR(hi.x, 2.5f, 1e-5f);
  EXPECT_NEAR(hi.y, 10.0f, 1e-5f);
  EXPECT_NEAR(hi.z, 7.5f, 1e-5f);
  // The centre of voxel (0,0,0) is half a voxel in from the corner.
  const glm::vec3 v0 = at({0.5f / 10, 0.5f / 20, 0.5f / 5});
  EXPECT_NEAR(v0.x, -2.25f, 1e-5f);
  EXPECT_NEAR(v0.z, -6.0f, 1e-5f);

  Volume moved = vol;
  const glm::mat4 twice = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));  // a placement is affine
  moved.setModelToWorld(twice);
  EXPECT_EQ(moved.modelToWorld(), twice);
}

TEST(Volume, RefusesAPlacementOrDataRangeThatShowsNothing) {
  Volume v({2, 2, 2}, VoxelType::UInt8, std::vector<std::byte>(8));
  const glm::mat4 good = v.modelToWorld();
  auto refused = [&](const glm::mat4& m) {
    try {
      v.setModelToWorld(m);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("<accepted>");
  };
  glm::mat4 nan = good;
  nan[3][0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(refused(nan).find("not finite"), std::string::npos);
  EXPECT_NE(refused(glm::scale(good, glm::vec3(1e30f, 1, 1))).find("more than the 1e9 mm"), std::string::npos);
  glm::mat4 far = good;
  far[3][2] = 1e12f;
  EXPECT_NE(refused(far).find("beyond 1e9 mm"), std::string::npos);
  glm::mat4 flat = good;
  flat[2] = glm::vec4(0.0f);
  EXPECT_NE(refused(flat).find("degenerate"), std::string::npos);
  EXPECT_EQ(v.modelToWorld(), good) << "a refused matrix changes nothing";
  EXPECT_THROW(v.setDataRange({5.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(v.setDataRange({0.0, std::nan("")}), std::invalid_argument);
  v.setDataRange({1.0, 1.0});
  EXPECT_EQ(v.dataRange(), glm::dvec2(1.0, 1.0));
}

TEST(VolumeSequence, ChecksItsSteps) {
  EXPECT_THROW(VolumeSequence({}, {}), std::invalid_argument);
  EXPECT_THROW(VolumeSequence({tiny({2, 2, 2})}, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(VolumeSequence({tiny({2, 2, 2}), tiny({2, 2, 3})}, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(VolumeSequence({tiny({2, 2, 2}), tiny({2, 2, 2}, VoxelType::Int16)}, {0.0, 1.0}),
               std::invalid_argument);
  EXPECT_THROW(VolumeSequence({tiny({2, 2, 2}), nullptr}, {0.0, 1.0}), std::invalid_argument);

  auto a = tiny({2, 2, 2});
  auto b = tiny({2, 2, 2});
  const VolumeSequence seq({a, b}, {0.0, 0.5});
  EXPECT_EQ(seq.size(), 2u);
  EXPECT_EQ(seq.step(0), a);
  EXPECT_EQ(seq.step(1), b);
  EXPECT_EQ(seq.time(1), 0.5);
  EXPECT_EQ(seq.steps().size(), 2u);
  EXPECT_THROW(seq.step(2), std::out_of_range);
}

}  // namespace
}  // namespace voxflow

TEST(VolumeSequence, StepsShareOneDataRangeSoOneTransferFunctionMeansTheSameAtEveryStep) {
  auto make = [](std::uint8_t lo, std::uint8_t hi) {
    std::vector<std::byte> v{std::byte{lo}, std::byte{hi}};
    return std::make_shared<voxflow::Volume>(glm::ivec3(2, 1, 1), voxflow::VoxelType::UInt8, std::move(v));
  };
  auto seq = voxflow::VolumeSequence::withSharedDataRange({make(10, 100), make(20, 200)}, {0.0, 1.0});
  EXPECT_EQ(seq.step(0)->valueRange(), glm::dvec2(10, 100));  // what is stored
  EXPECT_EQ(seq.step(0)->dataRange(), glm::dvec2(10, 200));   // what maps to [0,1]
  EXPECT_EQ(seq.step(1)->dataRange(), glm::dvec2(10, 200));
  // Value 100 means the same at both steps.
  EXPECT_NEAR(seq.step(0)->normalizedAt(1, 0, 0), 90.0f / 190.0f, 1e-6);
  EXPECT_NEAR(seq.step(1)->normalizedAt(0, 0, 0), 10.0f / 190.0f, 1e-6);
}
