// The histogram the editor draws under a transfer function: of the channel
// the function classifies, normalised as its renderer normalises it (one
// channel of several by that channel's own range).
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "histogram.h"

using namespace voxflow;

TEST(EditorHistogram, EachChannelOverItsOwnRange) {
  // 10 x 1 x 1, two channels: channel 0 holds 0..9, channel 1 holds 100 + 10 i.
  std::vector<std::byte> bytes;
  for (int i = 0; i < 10; ++i) {
    bytes.push_back(static_cast<std::byte>(i));
    bytes.push_back(static_cast<std::byte>(100 + 10 * i));
  }
  const auto v = std::make_shared<const Volume>(glm::ivec3(10, 1, 1), VoxelType::UInt8, 2, std::move(bytes));
  editor::HistogramCache cache;
  for (int c = 0; c < 2; ++c) {
    const auto& h = cache.get(v, c, 10);
    ASSERT_EQ(h.size(), 10u) << c;
    // Ten evenly spread values over the channel's own range: one a bin. (Over
    // the union 0..190 channel 0 would fill the first bin alone.)
    for (int b = 0; b < 10; ++b) EXPECT_EQ(h[b], 1.0f) << "channel " << c << " bin " << b;
  }
  EXPECT_TRUE(cache.get(v, 2, 10).empty());  // a channel the volume lacks: nothing to draw
  EXPECT_TRUE(cache.get(nullptr, 0, 10).empty());
}

TEST(EditorHistogram, AOneChannelVolumeOverItsDataRange) {
  std::vector<std::byte> bytes(8, std::byte{0});
  bytes[7] = std::byte{200};
  auto v = std::make_shared<Volume>(glm::ivec3(2, 2, 2), VoxelType::UInt8, std::move(bytes));
  v->setDataRange({0.0, 400.0});  // a series' shared range: 200 is half way
  const auto h = editor::computeHistogram(*v, 4);
  EXPECT_EQ(h, (std::vector<float>{7.0f, 0.0f, 1.0f, 0.0f}));
}
