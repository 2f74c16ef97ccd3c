// The multi-channel phantom: three interleaved channels, each voxel of
// channel c set exactly where sphere c is (its peak inside, 0 well outside,
// a one-voxel edge between), each channel's range its own peak.
#include <gtest/gtest.h>

#include <cmath>

#include "phantoms/channel_spheres.h"
#include "phantoms/phantom.h"

namespace voxflow {
namespace {

TEST(PhantomChannels, ByNameIsThreeChannelsOfOneStep) {
  ASSERT_TRUE(phantomFromName("channels").has_value());
  EXPECT_EQ(*phantomFromName("channels"), Phantom::Channels);
  EXPECT_EQ(phantomName(Phantom::Channels), "channels");
  EXPECT_NE(phantomNames().find("channels"), std::string_view::npos);
  const VolumeSequence seq = makePhantom(Phantom::Channels, 32);
  ASSERT_EQ(seq.size(), 1u);
  const Volume& v = *seq.step(0);
  EXPECT_EQ(v.channels(), 3);
  EXPECT_EQ(v.dimensions(), glm::ivec3(32));
  EXPECT_EQ(v.voxelType(), VoxelType::UInt8);
  EXPECT_EQ(v.bytes().size(), 32u * 32 * 32 * 3);
  EXPECT_FLOAT_EQ(v.worldExtent().x, 128.0f);
  EXPECT_THROW(makeChannelSpheres(4), std::invalid_argument);
}

TEST(PhantomChannels, EachChannelHoldsItsOwnSphereAndPeak) {
  const int n = 48;
  const ChannelSpheresGeometry g;
  const auto volume = makeChannelSpheres(n, g).step(0);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(volume->channelRange(c), glm::dvec2(0.0, g.peaks[static_cast<std::size_t>(c)])) << "channel " << c;
    int inside = 0, outside = 0;
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const glm::vec3 p = (glm::vec3(x, y, z) + 0.5f) / static_cast<float>(n);
          const float d = g.spheres[static_cast<std::size_t>(c)].signedDistance(p) * n;  // in voxels
          const double value = volume->valueAt(x, y, z, c);
          if (d < -1.0f) {
            ASSERT_EQ(value, g.peaks[static_cast<std::size_t>(c)]) << c << " at " << x << "," << y << "," << z;
            ++inside;
          } else if (d > 1.0f) {
            ASSERT_EQ(value, 0.0) << c << " at " << x << "," << y << "," << z;
            ++outside;
          }
        }
    // A sphere of radius r covers about 4/3 pi r^3 of the grid.
    const double r = g.spheres[static_cast<std::size_t>(c)].radii.x * n;
    EXPECT_NEAR(inside, 4.0 / 3.0 * M_PI * std::pow(r - 1.0, 3.0), 0.1 * inside) << "channel " << c;
    EXPECT_GT(outside, n * n * n / 2);
  }
  // The spheres are at different places: the centre of sphere 0 is empty in channel 1.
  const glm::ivec3 c0 = glm::ivec3(g.spheres[0].centre * static_cast<float>(n));
  EXPECT_EQ(volume->valueAt(c0.x, c0.y, c0.z, 0), g.peaks[0]);
  EXPECT_EQ(volume->valueAt(c0.x, c0.y, c0.z, 1), 0.0);
}

}  // namespace
}  // namespace voxflow
