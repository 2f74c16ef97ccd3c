// BrickRanges and the empty-space maps: each brick's range holds every
// trilinear sample taken inside the brick (the apron), the distances are the
// Chebyshev distances a brute force finds, and the brick selections follow
// the transfer function, the iso value and the MIP levels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "voxflow/data/brick_ranges.h"
#include "voxflow/data/empty_space.h"
#include "voxflow/data/volume.h"

namespace voxflow {
namespace {

template <class T>
std::shared_ptr<const Volume> volumeOf(glm::ivec3 dims, VoxelType type, const std::vector<T>& values) {
  std::vector<std::byte> bytes(values.size() * sizeof(T));
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return std::make_shared<const Volume>(dims, type, std::move(bytes));
}

std::size_t at(glm::ivec3 d, int x, int y, int z) { return (static_cast<std::size_t>(z) * d.y + y) * d.x + x; }

// Odd sizes: bricks at the far faces are partial.
constexpr glm::ivec3 kDims{21, 13, 17};

TEST(BrickRanges, AreTheMinAndMaxOverEachBrickAndItsOneVoxelApron) {
  std::mt19937 random(7);
  std::vector<std::uint16_t> values(static_cast<std::size_t>(kDims.x) * kDims.y * kDims.z);
  for (auto& v : values) v = static_cast<std::uint16_t>(random() % 60000);
  const auto volume = volumeOf(kDims, VoxelType::UInt16, values);
  const BrickRanges ranges(*volume);
  ASSERT_EQ(ranges.bricks(), glm::ivec3(3, 2, 3));
  constexpr int B = BrickRanges::kSize;
  for (int bz = 0; bz < 3; ++bz)
    for (int by = 0; by < 2; ++by)
      for (int bx = 0; bx < 3; ++bx) {
        float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
        for (int z = std::max(0, bz * B - 1); z <= std::min(kDims.z - 1, bz * B + B); ++z)
          for (int y = std::max(0, by * B - 1); y <= std::min(kDims.y - 1, by * B + B); ++y)
            for (int x = std::max(0, bx * B - 1); x <= std::min(kDims.x - 1, bx * B + B); ++x) {
              lo = std::min(lo, static_cast<float>(values[at(kDims, x, y, z)]));
              hi = std::max(hi, static_cast<float>(values[at(kDims, x, y, z)]));
            }
        const glm::vec2 r = ranges.range(ranges.index({bx, by, bz}));
        EXPECT_EQ(r, glm::vec2(lo, hi)) << bx << " " << by << " " << bz;
      }
}

TEST(BrickRanges, HoldEveryTrilinearSampleInsideTheBrick) {
  // One bright voxel just past a brick's border: the neighbouring brick's
  // samples blend it in, so its range must include it.
  std::vector<std::uint8_t> values(static_cast<std::size_t>(kDims.x) * kDims.y * kDims.z, 10);
  values[at(kDims, 8, 4, 4)] = 250;  // first voxel of brick x = 1
  values[at(kDims, 3, 12, 16)] = 0;  // a corner of the volume
  const auto volume = volumeOf(kDims, VoxelType::UInt8, values);
  const BrickRanges ranges(*volume);
  EXPECT_EQ(ranges.range(ranges.index({0, 0, 0})), glm::vec2(10, 250));  // apron: voxel 8 blends into brick 0
  EXPECT_EQ(ranges.range(ranges.index({1, 0, 0})), glm::vec2(10, 250));
  EXPECT_EQ(ranges.range(ranges.index({2, 0, 0})), glm::vec2(10, 10));
  EXPECT_EQ(ranges.range(ranges.index({0, 1, 2})), glm::vec2(0, 10));

  // And in general: random points, sampled as the GPU does (voxel centres at
  // i + 0.5, clamp to the edge), lie within their brick's range.
  std::mt19937 random(3);
  std::vector<std::uint8_t> noise(values.size());
  for (auto& v : noise) v = static_cast<std::uint8_t>(random() % 256);
  const auto noisy = volumeOf(kDims, VoxelType::UInt8, noise);
  const BrickRanges noisyRanges(*noisy);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int n = 0; n < 20000; ++n) {
    const glm::dvec3 u(unit(random) * kDims.x, unit(random) * kDims.y, unit(random) * kDims.z);
    const glm::dvec3 c = u - 0.5, f0 = glm::floor(c), f = c - f0;
    double sample = 0.0;
    for (int k = 0; k < 8; ++k) {
      glm::ivec3 i(static_cast<int>(f0.x) + (k & 1), static_cast<int>(f0.y) + ((k >> 1) & 1),
                   static_cast<int>(f0.z) + ((k >> 2) & 1));
      i = glm::clamp(i, glm::ivec3(0), kDims - 1);
      const double w = ((k & 1) ? f.x : 1 - f.x) * (((k >> 1) & 1) ? f.y : 1 - f.y) * (((k >> 2) & 1) ? f.z : 1 - f.z);
      sample += w * noise[at(kDims, i.x, i.y, i.z)];
    }
    const glm::ivec3 b = glm::ivec3(glm::floor(u / double(BrickRanges::kSize)));
    const glm::vec2 r = noisyRanges.range(noisyRanges.index(b));
    ASSERT_GE(sample, r.x - 1e-9);
    ASSERT_LE(sample, r.y + 1e-9);
  }
}

TEST(BrickRanges, IgnoreNonFiniteFloats) {
  std::vector<float> values(static_cast<std::size_t>(kDims.x) * kDims.y * kDims.z, 1.5f);
  values[at(kDims, 2, 2, 2)] = std::numeric_limits<float>::quiet_NaN();
  values[at(kDims, 3, 2, 2)] = -7.0f;
  const auto volume = volumeOf(kDims, VoxelType::Float32, values);
  const BrickRanges ranges(*volume);
  EXPECT_EQ(ranges.range(0), glm::vec2(-7.0f, 1.5f));
}

TEST(EmptySpace, DistancesAreTheChebyshevDistancesToTheNearestBrickToSample) {
  const glm::ivec3 grid{9, 6, 7};
  std::mt19937 random(11);
  std::vector<std::uint8_t> must(static_cast<std::size_t>(grid.x) * grid.y * grid.z, 0);
  for (auto& m : must) m = random() % 23 == 0 ? 1 : 0;
  const auto d = chebyshevDistances(grid, must);
  for (int z = 0; z < grid.z; ++z)
    for (int y = 0; y < grid.y; ++y)
      for (int x = 0; x < grid.x; ++x) {
        int best = 255;
        for (int c = 0; c < grid.z; ++c)
          for (int b = 0; b < grid.y; ++b)
            for (int a = 0; a < grid.x; ++a)
              if (must[at(grid, a, b, c)])
                best = std::min(best, std::max({std::abs(a - x), std::abs(b - y), std::abs(c - z)}));
        ASSERT_EQ(d[at(grid, x, y, z)], best) << x << " " << y << " " << z;
      }
  // Nothing to sample: everything may be skipped, as far as a byte says.
  const auto none = chebyshevDistances(grid, std::vector<std::uint8_t>(must.size(), 0));
  EXPECT_TRUE(std::all_of(none.begin(), none.end(), [](std::uint8_t v) { return v == 255; }));
}

TEST(EmptySpace, SelectsTheBricksTheRendererMustSample) {
  // Voxels x < 7 hold 0..40, x = 7..14 hold 100..114, x >= 15 hold 200 (a
  // uint8 volume, range 0..200). With the aprons: brick 0 (x 0..8) 0..102,
  // brick 1 (x 7..16) 100..200, brick 2 (x 15..20) 200 only.
  std::vector<std::uint8_t> values(static_cast<std::size_t>(kDims.x) * kDims.y * kDims.z);
  for (int z = 0; z < kDims.z; ++z)
    for (int y = 0; y < kDims.y; ++y)
      for (int x = 0; x < kDims.x; ++x)
        values[at(kDims, x, y, z)] = static_cast<std::uint8_t>(x < 7 ? 5 * x + (y % 3) * 5 : x < 15 ? 100 + (x - 9 + 2) * 2 : 200);
  const auto volume = volumeOf(kDims, VoxelType::UInt8, values);
  const BrickRanges ranges(*volume);
  const glm::vec2 toNormalized = normalizedMapping(*volume);
  EXPECT_FLOAT_EQ(toNormalized.x, 1.0f / 200.0f);

  // A table visible only for normalised values in [0.52, 0.58] (104..116).
  std::vector<std::uint8_t> alpha(4096, 0);
  for (int i = 0; i < 4096; ++i) {
    const double v = i / 4095.0;
    if (v >= 0.52 && v <= 0.58) alpha[static_cast<std::size_t>(i)] = 9;
  }
  const auto visible = bricksVisibleIn(ranges, toNormalized, alpha);
  for (int by = 0; by < 2; ++by)
    for (int bz = 0; bz < 3; ++bz) {
      EXPECT_EQ(visible[ranges.index({0, by, bz})], 0);
      EXPECT_EQ(visible[ranges.index({1, by, bz})], 1);
      EXPECT_EQ(visible[ranges.index({2, by, bz})], 0);
    }
  // ISO at 0.99 (198): only the bricks that reach 200.
  const auto reaching = bricksReaching(ranges, toNormalized, 0.99f);
  EXPECT_EQ(reaching[ranges.index({0, 0, 0})], 0);
  EXPECT_EQ(reaching[ranges.index({1, 0, 0})], 1) << "its apron holds voxel 16 = 200";
  EXPECT_EQ(reaching[ranges.index({2, 0, 0})], 1);
  // MIP: above 0.7, the last two bricks (apron); levels ascend and are brick maxima.
  const auto above = bricksAbove(ranges, toNormalized, 0.7f);
  EXPECT_EQ(above[ranges.index({0, 1, 1})], 0);
  EXPECT_EQ(above[ranges.index({2, 1, 1})], 1);
  const auto levels = mipLevels(ranges, toNormalized);
  EXPECT_TRUE(std::is_sorted(levels.begin(), levels.end()));
  for (float level : levels) {
    bool isMaximum = false;
    for (const auto& r : ranges.ranges()) isMaximum |= std::abs(r.y * toNormalized.x + toNormalized.y - level) < 1e-6f;
    EXPECT_TRUE(isMaximum) << level;
  }
}

}  // namespace
}  // namespace voxflow
