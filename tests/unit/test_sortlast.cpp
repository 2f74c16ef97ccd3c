// Sort-last compositing without MPI: the k-d split, the visibility order
// against rays cast by brute force, and direct send and binary swap with 1 to
// 9 simulated ranks against compositing every pixel in order.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "voxflow/sortlast/composite_schedule.h"
#include "voxflow/sortlast/kd_partition.h"
#include "voxflow/sortlast/visibility_order.h"
#include "sortlast_test_layers.h"

using namespace voxflow::sortlast;
using voxflow::sortlast::test::largestDifference;
using voxflow::sortlast::test::randomLayers;

namespace {

int floorLog2(int n) {
  int d = 0;
  while ((2 << d) <= n) ++d;
  return d;
}

// The 26 directions from a cube's centre to its face centres, edges and corners.
std::vector<glm::vec3> directions26() {
  std::vector<glm::vec3> d;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z) d.push_back(glm::normalize(glm::vec3(x, y, z)));
  return d;
}

// Entry and exit of a ray in a box, or nothing.
std::optional<std::pair<float, float>> hit(glm::vec3 o, glm::vec3 dir, const Box& b) {
  float t0 = 0.0f, t1 = 1e30f;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-12f) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return std::nullopt;
      continue;
    }
    float ta = (b.lo[a] - o[a]) / dir[a], tb = (b.hi[a] - o[a]) / dir[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  if (t1 - t0 < 1e-3f) return std::nullopt;  // grazing an edge or a face
  return std::make_pair(t0, t1);
}

}  // namespace

TEST(SortLastPartition, BricksTileTheVolumeOnceWithLeavesAtTwoDepthsAtMost) {
  for (glm::ivec3 dims : {glm::ivec3(17, 9, 5), glm::ivec3(8, 8, 8), glm::ivec3(3, 40, 2)}) {
    for (int n = 1; n <= 9; ++n) {
      SCOPED_TRACE("dims " + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" + std::to_string(dims.z) +
                   ", " + std::to_string(n) + " ranks");
      const KdPartition p = partitionVolume(dims, n);
      ASSERT_EQ(p.rankCount(), n);
      std::vector<int> owners(static_cast<std::size_t>(dims.x) * dims.y * dims.z, 0);
      long long smallest = 1LL << 60, largest = 0;
      for (const Box& b : p.bricks) {
        ASSERT_TRUE(glm::all(glm::lessThan(b.lo, b.hi)));
        smallest = std::min(smallest, b.voxels());
        largest = std::max(largest, b.voxels());
        for (int z = b.lo.z; z < b.hi.z; ++z)
          for (int y = b.lo.y; y < b.hi.y; ++y)
            for (int x = b.lo.x; x < b.hi.x; ++x) ++owners[(static_cast<std::size_t>(z) * dims.y + y) * dims.x + x];
      }
      EXPECT_TRUE(std::all_of(owners.begin(), owners.end(), [](int c) { return c == 1; }));
      // Balanced: voxels in proportion to ranks, up to rounding at each cut.
      EXPECT_LE(largest, 3 * smallest);
      for (const KdNode& node : p.nodes)
        if (node.isLeaf()) {
          EXPECT_GE(node.depth, floorLog2(n));
          EXPECT_LE(node.depth, floorLog2(n) + ((1 << floorLog2(n)) == n ? 0 : 1));
        }
    }
  }
}

TEST(SortLastPartition, GhostLayerGrowsOnlyTowardsNeighbours) {
  const KdPartition p = partitionVolume({16, 8, 8}, 2);
  EXPECT_EQ(p.bricks[0], (Box{{0, 0, 0}, {8, 8, 8}}));
  EXPECT_EQ(p.withGhost(0, 1), (Box{{0, 0, 0}, {9, 8, 8}}));
  EXPECT_EQ(p.withGhost(1, 1), (Box{{7, 0, 0}, {16, 8, 8}}));
}

TEST(SortLastPartition, RefusesMoreRanksThanSlabs) {
  EXPECT_THROW(partitionVolume({1, 1, 3}, 4), std::invalid_argument);
  EXPECT_THROW(partitionVolume({4, 4, 4}, 0), std::invalid_argument);
}

TEST(SortLastVisibility, OrderMatchesRaysCastFromTwentySixDirections) {
  const glm::ivec3 dims(12, 10, 8);
  const glm::vec3 centre = glm::vec3(dims) * 0.5f;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int n = 1; n <= 9; ++n) {
    const KdPartition p = partitionVolume(dims, n);
    for (const glm::vec3& dir : directions26())
      for (float distance : {200.0f, 7.0f}) {  // far, and close enough to be inside the bounding sphere
        const glm::vec3 eye = centre + dir * distance;
        // Perspective rays from the eye, and parallel rays travelling along -dir.
        for (bool parallel : {false, true}) {
          const std::vector<int> order = parallel ? frontToBackAlong(p, -dir) : frontToBack(p, eye);
          ASSERT_EQ(order.size(), static_cast<std::size_t>(n));
          std::vector<int> position(n);
          for (int i = 0; i < n; ++i) position[order[i]] = i;
          for (int k = 0; k < 300; ++k) {
            const glm::vec3 target(u(random) * dims.x, u(random) * dims.y, u(random) * dims.z);
            const glm::vec3 ray = parallel ? -dir : glm::normalize(target - eye);
            const glm::vec3 origin = parallel ? target + dir * 100.0f : eye;
            std::vector<std::pair<float, int>> entries;
            for (int r = 0; r < n; ++r)
              if (auto h = hit(origin, ray, p.bricks[r])) entries.push_back({h->first, r});
            std::sort(entries.begin(), entries.end());
            for (std::size_t i = 1; i < entries.size(); ++i)
              ASSERT_LT(position[entries[i - 1].second], position[entries[i].second])
                  << n << " ranks, " << (parallel ? "parallel" : "perspective") << ", eye (" << eye.x << ", "
                  << eye.y << ", " << eye.z << "): the ray meets brick " << entries[i - 1].second << " before "
                  << entries[i].second;
          }
        }
      }
  }
}

namespace {

// Every pixel composited through all layers in `order`, one after another.
Layer reference(const std::vector<Layer>& layers, const std::vector<int>& order, CompositeOp op) {
  Layer out(layers[0].size, op);
  Rect all{glm::ivec2(0), out.size};
  for (int r : order) combine(out, cut(layers[r], all), op, false);
  return out;
}

}  // namespace

TEST(SortLastCompositing, DirectSendBinarySwapAndRadixKEqualCompositingInOrder) {
  const glm::ivec2 size(23, 17);  // odd, so the halves are uneven
  std::mt19937 random(11);
  const auto dirs = directions26();
  for (CompositeOp op : {CompositeOp::Over, CompositeOp::Max, CompositeOp::Min, CompositeOp::NearestDepth})
    for (int n = 1; n <= 9; ++n) {
      const KdPartition p = partitionVolume({20, 16, 12}, n);
      for (int v = 0; v < 4; ++v) {
        const glm::vec3 eye = glm::vec3(10, 8, 6) + dirs[(n * 7 + v * 5) % dirs.size()] * 100.0f;
        const std::vector<int> order = frontToBack(p, eye);
        const auto layers = randomLayers(n, size, op, random);
        const Layer expected = reference(layers, order, op);
        SCOPED_TRACE("op " + std::to_string(static_cast<int>(op)) + ", " + std::to_string(n) + " ranks");
        EXPECT_LT(largestDifference(runPlan(planDirectSend(n, size, order), layers, op), expected), 1e-5f);
        EXPECT_LT(largestDifference(runPlan(planBinarySwap(p, eye, size), layers, op), expected), 1e-5f);
        EXPECT_LT(largestDifference(runPlan(planRadixK(p, eye, size), layers, op), expected), 1e-5f);
      }
    }
}

TEST(SortLastCompositing, RadixKTakesHalfTheRoundsOfBinarySwapAndEndsWithAPartEach) {
  for (int n : {4, 8, 16}) {
    const KdPartition p = partitionVolume({32, 32, 32}, n);
    const glm::vec3 eye(16, -80, 16);
    const CompositePlan swap = planBinarySwap(p, eye, {64, 48});
    const CompositePlan radix = planRadixK(p, eye, {64, 48});
    EXPECT_EQ(radix.rounds.size(), (swap.rounds.size() + 1) / 2) << n << " ranks";
    long long pixels = 0;
    for (const Rect& r : radix.finalRegion) pixels += static_cast<long long>((r.hi - r.lo).x) * (r.hi - r.lo).y;
    EXPECT_EQ(pixels, 64 * 48) << n << " ranks: the final parts tile the image";
  }
}

TEST(SortLastCompositing, TheVisibleRectangleIsTheBoundsOfEveryNonEmptyPixel) {
  std::mt19937 random(3);
  for (int trial = 0; trial < 300; ++trial) {
    const glm::ivec2 size(1 + static_cast<int>(random() % 40), 1 + static_cast<int>(random() % 30));
    Layer layer(size, CompositeOp::Over);
    // A few blobs, lines and single pixels (or nothing), anywhere.
    const int marks = static_cast<int>(random() % 5);
    for (int m = 0; m < marks; ++m) {
      const glm::ivec2 a(static_cast<int>(random() % size.x), static_cast<int>(random() % size.y));
      const glm::ivec2 b = glm::min(size, a + glm::ivec2(1 + static_cast<int>(random() % 6), 1 + static_cast<int>(random() % 6)));
      for (int y = a.y; y < b.y; ++y)
        for (int x = a.x; x < b.x; ++x) layer.color[layer.at(x, y)] = glm::vec4(0.1f, 0.0f, 0.0f, 0.1f);
    }
    const Rect region{glm::ivec2(static_cast<int>(random() % size.x), static_cast<int>(random() % size.y)), size};
    Rect expected{glm::ivec2(1 << 30), glm::ivec2(-(1 << 30))};
    for (int y = region.lo.y; y < region.hi.y; ++y)
      for (int x = region.lo.x; x < region.hi.x; ++x)
        if (!isEmptyPixel(layer, layer.at(x, y), CompositeOp::Over)) {
          expected.lo = glm::min(expected.lo, glm::ivec2(x, y));
          expected.hi = glm::max(expected.hi, glm::ivec2(x + 1, y + 1));
        }
    if (expected.empty()) expected = Rect{};
    const Rect got = visibleRect(layer, region, CompositeOp::Over);
    ASSERT_EQ(got.lo, expected.lo) << "trial " << trial;
    ASSERT_EQ(got.hi, expected.hi) << "trial " << trial;
  }
}

TEST(SortLastCompositing, OverInTheWrongOrderIsNotTheSamePicture) {
  // The check above can fail: "over" is not commutative.
  Layer a({8, 8}, CompositeOp::Over), b = a;
  // Both layers cover the whole image, so they overlap.
  for (auto* l : {&a, &b}) {
    for (auto& c : l->color) c = l == &a ? glm::vec4(0.5f, 0, 0, 0.5f) : glm::vec4(0, 0.4f, 0, 0.8f);
    for (auto& k : l->key) k = 0.5f;
  }
  EXPECT_GT(largestDifference(reference({a, b}, {0, 1}, CompositeOp::Over),
                              reference({a, b}, {1, 0}, CompositeOp::Over)),
            0.1f);
}

TEST(SortLastCompositing, MaxTiesKeepTheFrontPixel) {
  Layer front({1, 1}, CompositeOp::Max), back = front;
  front.key[0] = back.key[0] = 0.7f;
  front.color[0] = glm::vec4(1, 0, 0, 1);
  back.color[0] = glm::vec4(0, 1, 0, 1);
  const Rect all{{0, 0}, {1, 1}};
  Layer out({1, 1}, CompositeOp::Max);
  combine(out, cut(back, all), CompositeOp::Max, false);
  combine(out, cut(front, all), CompositeOp::Max, true);
  EXPECT_EQ(out.color[0], glm::vec4(1, 0, 0, 1));
}

TEST(SortLastCompositing, BinarySwapSendsAtMostTwiceTheImageAndEmptyRanksNothing) {
  const glm::ivec2 size(64, 48);
  const std::size_t imageBytes = static_cast<std::size_t>(size.x) * size.y * kBytesPerPixel;
  std::mt19937 random(5);
  for (int n = 1; n <= 9; ++n) {
    const KdPartition p = partitionVolume({32, 32, 32}, n);
    const glm::vec3 eye(16, -80, 16);
    std::vector<Layer> layers;
    for (int r = 0; r < n; ++r) {
      Layer l(size, CompositeOp::Over);
      if (r != 1)  // rank 1 sees nothing at all
        for (std::size_t i = 0; i < l.color.size(); ++i) {
          l.color[i] = glm::vec4(0.1f, 0.1f, 0.1f, 0.2f);
          l.key[i] = 0.5f;
        }
      layers.push_back(std::move(l));
    }
    Traffic swap, direct;
    runPlan(planBinarySwap(p, eye, size), layers, CompositeOp::Over, &swap);
    runPlan(planDirectSend(n, size, frontToBack(p, eye)), layers, CompositeOp::Over, &direct);
    for (int r = 0; r < n; ++r) {
      EXPECT_LE(swap.bytesSent[r], 2 * imageBytes) << n << " ranks, rank " << r;
      EXPECT_LE(direct.bytesSent[r], imageBytes) << n << " ranks, rank " << r;
    }
    if (n > 1) {
      // It only passes on the band it owns, composited from the others.
      EXPECT_EQ(direct.bytesSent[1], direct.gatherBytes[1]) << n << " ranks: the rank that saw nothing sent its own";
    }
  }
}
