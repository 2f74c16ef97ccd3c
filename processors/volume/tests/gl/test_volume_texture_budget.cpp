// The volume texture cache under a memory budget: least recently used
// volumes are evicted, the one being drawn never; a 4D series larger than the
// budget still plays (one step uploading at a time) and every step looks as
// it does with all steps resident; the budget setting is read and checked.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "volume/tests/gl/test_raycaster_support.h"
#include "phantoms/phantom.h"

namespace voxflow::test {
namespace {

std::shared_ptr<const Volume> cube(int side, std::uint8_t value) {
  std::vector<std::byte> bytes(static_cast<std::size_t>(side) * side * side, std::byte{value});
  return std::make_shared<const Volume>(glm::ivec3(side), VoxelType::UInt8, std::move(bytes));
}

class VolumeTextureBudget : public RayCasterGlTest {};

TEST_F(VolumeTextureBudget, EvictsTheLeastRecentlyUsedVolumes) {
  gl::VolumeTextures cache;
  cache.setBudget(80 * 1024);  // two 32^3 uint8 volumes (32 KiB each), not three
  const auto a = cube(32, 1), b = cube(32, 2), c = cube(32, 3), d = cube(32, 4);
  cache.get(a);
  cache.get(b);
  EXPECT_EQ(cache.residentBytes(), 64u * 1024);
  EXPECT_EQ(cache.evictionCount(), 0u);
  cache.get(c);  // a is the least recently used
  EXPECT_FALSE(cache.holds(*a));
  EXPECT_TRUE(cache.holds(*b));
  EXPECT_TRUE(cache.holds(*c));
  EXPECT_EQ(cache.evictionCount(), 1u);
  cache.get(b);  // now c is
  cache.get(d);
  EXPECT_TRUE(cache.holds(*b));
  EXPECT_FALSE(cache.holds(*c));
  EXPECT_TRUE(cache.holds(*d));
  EXPECT_LE(cache.residentBytes(), cache.budget());
  EXPECT_EQ(cache.uploadCount(), 4u);
  cache.get(a);  // back: uploaded again
  EXPECT_EQ(cache.uploadCount(), 5u);
}

TEST_F(VolumeTextureBudget, AVolumeLargerThanTheBudgetStillRendersAlone) {
  gl::VolumeTextures cache;
  cache.setBudget(10 * 1024);
  const auto big = cube(32, 9), other = cube(32, 7);
  const gl::Texture& t = cache.get(big);
  EXPECT_TRUE(t);
  EXPECT_TRUE(cache.holds(*big));
  cache.get(other);
  EXPECT_FALSE(cache.holds(*big));
  EXPECT_TRUE(cache.holds(*other));
  EXPECT_EQ(cache.size(), 1u);
}

TEST_F(VolumeTextureBudget, DerivedTexturesCountTowardsTheBudget) {
  gl::VolumeTextures cache;
  const auto a = cube(16, 1);
  cache.get(a);
  EXPECT_EQ(cache.residentBytes(), 4096u);
  cache.derived(a, "test/rgba8", [](const gl::Texture&) { return gl::Texture::create3D(GL_RGBA8, glm::ivec3(16)); });
  EXPECT_EQ(cache.residentBytes(), 4096u + 16384u);
}

TEST_F(VolumeTextureBudget, ASeriesLargerThanTheBudgetPlaysAndLooksTheSame) {
  const VolumeSequence series = makePhantom(Phantom::Heart, 48);
  ASSERT_GE(series.size(), 4u);
  build(series.step(0), 64);
  set("mode", "dvr");  // shaded: each step also holds its packed texture
  set("camera", axialCamera(400.0f, 140.0f));
  std::vector<std::vector<glm::vec4>> resident;
  for (std::size_t i = 0; i < series.size(); ++i) {
    source_->setVolume(series.step(i));
    resident.push_back(render()->colors());
  }
  const std::size_t perStep = textures_.residentBytes() / series.size();
  EXPECT_EQ(textures_.size(), series.size()) << "without a budget every step stays";

  // Now room for two steps; play forwards, then backwards.
  textures_.clear();
  textures_.setBudget(perStep * 5 / 2);
  const std::size_t uploadsBefore = textures_.uploadCount();
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < series.size(); ++i) order.push_back(i);
  for (std::size_t i = series.size(); i-- > 0;) order.push_back(i);
  for (std::size_t i : order) {
    SCOPED_TRACE("step " + std::to_string(i));
    source_->setVolume(series.step(i));
    const auto image = render();
    ASSERT_TRUE(image);
    EXPECT_EQ(image->colors(), resident[i]);
    EXPECT_LE(textures_.residentBytes(), textures_.budget());
    EXPECT_LE(textures_.size(), 2u);
  }
  EXPECT_GT(textures_.uploadCount() - uploadsBefore, series.size()) << "steps came back after eviction";
  EXPECT_GT(textures_.evictionCount(), 0u);
}

TEST_F(VolumeTextureBudget, TheSettingIsReadAndChecked) {
  ::setenv("VOXFLOW_TEXTURE_BUDGET_MB", "64", 1);
  EXPECT_EQ(gl::VolumeTextures::configuredBudget(), std::size_t{64} << 20);
  for (const char* bad : {"0", "-5", "12abc", "lots", "99999999999999999999"}) {
    ::setenv("VOXFLOW_TEXTURE_BUDGET_MB", bad, 1);
    try {
      gl::VolumeTextures::configuredBudget();
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("VOXFLOW_TEXTURE_BUDGET_MB"), std::string::npos);
    }
  }
  ::unsetenv("VOXFLOW_TEXTURE_BUDGET_MB");
  EXPECT_EQ(gl::VolumeTextures::configuredBudget(), gl::VolumeTextures::defaultBudget());
  EXPECT_GT(gl::VolumeTextures::defaultBudget(), std::size_t{0});
}

}  // namespace
}  // namespace voxflow::test
