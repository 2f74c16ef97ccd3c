// Measured quality of the motion edges on noisy data, with no hand tuning
// (numbers of the last run in docs/motion-on-real-data.md):
// the beating heart phantom (known geometry) with Gaussian noise added, a
// slice through the left ventricle rendered with the automatic opacity
// (Otsu's threshold of the whole series) and its edges found with the
// pre-filter, as MotionEdges does for each step:
//
//  - the edges of step t+1 lie within 1.5 px of the phantom's true class
//    boundary at t+1 (at least 95 % of them), and find at least 85 % of
//    it, up to a contrast-to-noise ratio of 4 (the myocardium-to-body
//    contrast of 140 over a noise sigma of 35);
//  - under 10 % of the edge pixels lie in fragments shorter than 12 px;
//  - another scanner's gain and offset change the edge pixel count < 10 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "perception/edge_detect/edge_detect.h"
#include "volume/slice_renderer/slice_renderer.h"
#include "volume/auto_opacity.h"
#include "voxflow/data/value_histogram.h"
#include "phantoms/heart.h"
#include "perception/tests/unit/test_motion_helpers.h"

using namespace voxflow;

namespace {

constexpr int kSize = 96;
constexpr float kSliceZ = 0.52f;  // through the ventricles' centres
// The smallest contrast across the boundary the threshold draws: the
// myocardium (180) against the body (40), in intensity units.
constexpr float kContrast = 140.0f;

// The phantom's steps with Gaussian noise of `sigma` (a scan, clamped to
// uint8), then that scan's values as another scanner writes them: a*v + b,
// clamped; `hot` puts a 2^3 block of 255 in a corner (a hot spot that
// stretches the data range, as real scans have).
VolumeSequence noisyHeart(float sigma, float gain = 1.0f, float offset = 0.0f, bool hot = false, unsigned seed = 21) {
  const VolumeSequence clean = makeHeart(kSize);
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const auto& v = *clean.step(i);
    std::vector<std::byte> bytes(v.bytes().begin(), v.bytes().end());
    auto clamp8 = [](float x) { return std::clamp(static_cast<int>(std::lround(x)), 0, 255); };
    for (auto& b : bytes) {
      const int scan = clamp8(static_cast<float>(std::to_integer<int>(b)) + sigma * noise(rng));
      b = static_cast<std::byte>(clamp8(gain * static_cast<float>(scan) + offset));
    }
    if (hot)
      for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
          for (int x = 0; x < 2; ++x) bytes[(static_cast<std::size_t>(z) * kSize + y) * kSize + x] = std::byte{255};
    steps.push_back(std::make_shared<Volume>(v.dimensions(), v.voxelType(), std::move(bytes), v.spacing()));
    times.push_back(clean.time(i));
  }
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

struct Edges {
  std::vector<glm::ivec2> pixels;  // edge pixels (one pixel wide)
  float threshold = 0.0f;          // the automatic one, normalised
  int width = 0, height = 0;
};

// As MotionEdges with renderer slice, opacity auto, the given pre-filter.
Edges edgesOf(const VolumeSequence& seq, int step, float smoothing, int minLength) {
  AutoOpacity opacity;
  opacity.properties()[0]->fromJson("auto");
  const auto& volume = seq.step(static_cast<std::size_t>(step));
  SliceSettings s;
  s.position = kSliceZ;
  s.transferFunction = opacity.apply(TransferFunction::preset("grayscale"), volume);
  const Image slice = renderSlice(*volume, s, {kSize, kSize});
  EdgeSettings e;
  e.smoothing = smoothing;
  e.minLength = minLength;
  e.thickness = 1.0f;  // the edge pixels themselves
  const Image edges = detectEdges(slice, e);
  Edges out;
  out.threshold = opacity.threshold(volume);
  out.width = edges.width();
  out.height = edges.height();
  for (int y = 0; y < edges.height(); ++y)
    for (int x = 0; x < edges.width(); ++x)
      if (edges.color(x, y).a > 0.5f) out.pixels.push_back({x, y});
  return out;
}

// The true class boundary at `step`: whether the phantom's tissue at a
// pixel position (continuous) of the slice is at or above the threshold.
struct Truth {
  HeartGeometry geometry;
  int step;
  float thresholdIntensity;
  bool operator()(glm::vec2 p) const {
    const glm::vec3 model((p.x) / kSize, 1.0f - p.y / kSize, (std::floor(kSliceZ * kSize) + 0.5f) / kSize);
    return geometry.intensity(geometry.tissueAt(model, step)) >= thresholdIntensity;
  }
};

// Share of pixels in 8-connected fragments of fewer than `n` pixels.
double shortFragmentShare(const Edges& e, int n) {
  std::vector<int> mark(static_cast<std::size_t>(e.width) * e.height, 0);
  for (auto p : e.pixels) mark[static_cast<std::size_t>(p.y) * e.width + p.x] = 1;
  int inShort = 0;
  for (auto start : e.pixels) {
    if (mark[static_cast<std::size_t>(start.y) * e.width + start.x] != 1) continue;
    std::vector<glm::ivec2> stack{start}, seen;
    mark[static_cast<std::size_t>(start.y) * e.width + start.x] = 2;
    while (!stack.empty()) {
      auto p = stack.back();
      stack.pop_back();
      seen.push_back(p);
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
          const int x = p.x + i, y = p.y + j;
          if (x < 0 || y < 0 || x >= e.width || y >= e.height) continue;
          int& m = mark[static_cast<std::size_t>(y) * e.width + x];
          if (m == 1) {
            m = 2;
            stack.push_back({x, y});
          }
        }
    }
    if (static_cast<int>(seen.size()) < n) inShort += static_cast<int>(seen.size());
  }
  return e.pixels.empty() ? 0.0 : static_cast<double>(inShort) / e.pixels.size();
}

// The threshold in the clean phantom's intensities (the normalised one
// maps back through the noisy data range).
float thresholdIntensity(const VolumeSequence& seq, float normalised, float gain, float offset) {
  const glm::dvec2 r = seq.step(0)->dataRange();
  const double v = r.x + normalised * (r.y - r.x);
  return static_cast<float>((v - offset) / gain);
}

// The pre-filter alone (no fragments dropped), so the share of short
// fragments is measured, not made zero by construction.
constexpr float kSmoothing = 2.0f;
constexpr int kMinLength = 0;

}  // namespace

TEST(MotionQuality, OtsuOfTheSeriesSplitsTheHeartFromItsSurroundings) {
  const VolumeSequence seq = noisyHeart(0.0f);
  const float t = otsuThreshold(autoHistogram(seq.step(0)));
  const float level = thresholdIntensity(seq, t, 1.0f, 0.0f);
  // Between the body (40) and the blood (90): the ventricles' myocardium
  // and blood are the bright class, lungs and body the dark one.
  EXPECT_GT(level, 40.0f);
  EXPECT_LT(level, 90.0f);
  // Every step shares it.
  for (std::size_t i = 1; i < seq.size(); ++i) EXPECT_EQ(otsuThreshold(autoHistogram(seq.step(i))), t);
}

TEST(MotionQuality, EdgesOfTheNextStepLieOnItsTrueBoundaryUpToCnr4) {
  const int t = 2;  // contracting: the boundary at t+1 differs from t's
  for (float sigma : {0.0f, 10.0f, 20.0f, 35.0f}) {  // CNR inf, 14, 7, 4
    const VolumeSequence seq = noisyHeart(sigma);
    const Edges e = edgesOf(seq, t + 1, kSmoothing, kMinLength);
    const Truth truth{HeartGeometry{}, t + 1, thresholdIntensity(seq, e.threshold, 1.0f, 0.0f)};
    ASSERT_FALSE(e.pixels.empty());
    int near = 0;
    for (auto p : e.pixels)
      if (motion_test::nearOutline(glm::vec2(p.x + 0.5f, p.y + 0.5f), 1.5f, truth)) ++near;
    // Recall: the true boundary's pixels with an edge within 1.5 px.
    int boundary = 0, found = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::vec2 c(x + 0.5f, y + 0.5f);
        if (!motion_test::nearOutline(c, 0.5f, truth)) continue;
        ++boundary;
        found += std::any_of(e.pixels.begin(), e.pixels.end(),
                             [&](glm::ivec2 q) { return glm::length(glm::vec2(q) + 0.5f - c) <= 1.5f; });
      }
    const double precision = static_cast<double>(near) / e.pixels.size();
    const double recall = static_cast<double>(found) / boundary;
    const double shortShare = shortFragmentShare(e, 12);
    std::printf("sigma %4.1f (CNR %s): %zu edge px, %.1f %% within 1.5 px of the boundary at t+1, "
                "%.1f %% of it found, %.1f %% in fragments < 12 px\n",
                sigma, sigma > 0 ? std::to_string(kContrast / sigma).substr(0, 4).c_str() : "inf", e.pixels.size(),
                100 * precision, 100 * recall, 100 * shortShare);
    EXPECT_GE(precision, 0.95) << "sigma " << sigma;
    EXPECT_GE(recall, 0.85) << "sigma " << sigma;
    EXPECT_LT(shortShare, 0.10) << "sigma " << sigma;
  }
}

TEST(MotionQuality, AnotherScannersGainAndOffsetChangeTheEdgesLittle) {
  const int step = 3;
  const float sigma = 20.0f;
  const Edges reference = edgesOf(noisyHeart(sigma), step, kSmoothing, kMinLength);
  struct Scanner {
    float gain, offset;
    bool hot;
  };
  for (auto [gain, offset, hot] : {Scanner{0.55f, 40.0f, false}, Scanner{1.3f, -10.0f, false},
                                   Scanner{0.55f, 40.0f, true}}) {
    const Edges other = edgesOf(noisyHeart(sigma, gain, offset, hot), step, kSmoothing, kMinLength);
    const double change = std::abs(static_cast<double>(other.pixels.size()) - reference.pixels.size()) /
                          reference.pixels.size();
    std::printf("gain %.2f offset %+.0f%s: %zu edge px against %zu (%.1f %%); thresholds %.3f and %.3f\n", gain,
                offset, hot ? " and a hot spot" : "", other.pixels.size(), reference.pixels.size(), 100 * change,
                other.threshold, reference.threshold);
    EXPECT_LT(change, 0.10) << "gain " << gain << " offset " << offset;
  }
}

TEST(AutoOpacity, OtsuSplitsTwoClassesInTheMiddleOfTheGap) {
  ValueHistogram h;
  h.counts[50] = 1000;
  h.counts[200] = 300;
  // Every split from bin 51 to 200 separates the classes equally well: the middle.
  EXPECT_FLOAT_EQ(otsuThreshold(h), (51 + 200) * 0.5f / ValueHistogram::kBins);
  // Within the upper class alone (one value) there is nothing to split.
  h.counts[230] = 300;
  const float upper = otsuThresholdAbove(h, otsuThreshold(h));
  EXPECT_GT(upper, 200.0f / ValueHistogram::kBins);
  EXPECT_LT(upper, 231.0f / ValueHistogram::kBins);
  EXPECT_FLOAT_EQ(otsuThreshold(ValueHistogram{}), 0.5f);
}

TEST(AutoOpacity, PercentileOfAUniformHistogram) {
  ValueHistogram h;
  h.counts.fill(10.0);
  for (float p : {0.1f, 0.5f, 0.9f}) EXPECT_NEAR(percentileThreshold(h, p), p, 1.0f / ValueHistogram::kBins);
}

TEST(AutoOpacity, StepOpacityKeepsTheColours) {
  const TransferFunction tf({{0.0f, {0, 0, 1, 0.2f}}, {1.0f, {1, 0, 0, 0.2f}}});
  const TransferFunction stepped = withStepOpacity(tf, 0.4f);
  for (float v : {0.0f, 0.2f, 0.39f}) EXPECT_FLOAT_EQ(stepped.evaluate(v).a, 0.0f) << v;
  for (float v : {0.4f, 0.7f, 1.0f}) EXPECT_FLOAT_EQ(stepped.evaluate(v).a, 1.0f) << v;
  for (float v : {0.0f, 0.2f, 0.5f, 0.9f}) {
    EXPECT_NEAR(stepped.evaluate(v).r, tf.evaluate(v).r, 1e-3f) << v;
    EXPECT_NEAR(stepped.evaluate(v).b, tf.evaluate(v).b, 1e-3f) << v;
  }
}

TEST(AutoOpacity, ASeriesSharesOneHistogramAndALoneVolumeHasNone) {
  auto volumeOf = [](std::uint8_t value) {
    return std::make_shared<Volume>(glm::ivec3(4, 4, 4), VoxelType::UInt8,
                                    std::vector<std::byte>(64, std::byte{value}));
  };
  const VolumeSequence seq = VolumeSequence::withSharedDataRange({volumeOf(10), volumeOf(250)}, {0.0, 1.0});
  const auto a = seriesHistogramOf(seq.step(0)), b = seriesHistogramOf(seq.step(1));
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a, b);
  EXPECT_DOUBLE_EQ(a->get().total(), 128.0);  // both steps
  EXPECT_DOUBLE_EQ(a->get().counts[0], 64.0);
  EXPECT_DOUBLE_EQ(a->get().counts[ValueHistogram::kBins - 1], 64.0);
  // Copies of a step (a port's data, a selector's output) know the series.
  const std::shared_ptr<const Volume> copy = seq.step(1);
  EXPECT_EQ(seriesHistogramOf(copy), a);
  const std::shared_ptr<const Volume> lone = volumeOf(7);
  EXPECT_EQ(seriesHistogramOf(lone), nullptr);
  EXPECT_DOUBLE_EQ(autoHistogram(lone).total(), 64.0);  // its own
  // A step put into a newer series belongs to that one only, and shares
  // its voxels (no copy).
  const VolumeSequence again = VolumeSequence::withSharedDataRange(
      {std::const_pointer_cast<Volume>(seq.step(0)), volumeOf(250)}, {0.0, 1.0});
  EXPECT_EQ(again.step(0).get(), seq.step(0).get());
  const auto c = seriesHistogramOf(again.step(0));
  ASSERT_NE(c, nullptr);
  EXPECT_NE(c, a);
  EXPECT_EQ(seriesHistogramOf(again.step(1)), c);
  EXPECT_DOUBLE_EQ(c->get().total(), 128.0);
  EXPECT_DOUBLE_EQ(c->get().counts[0], 64.0);  // the step of value 10
  // The histogram lives as long as a step of its series does, no longer.
  std::weak_ptr<const SeriesHistogram> weak;
  std::shared_ptr<const Volume> kept;
  {
    const VolumeSequence scoped = VolumeSequence::withSharedDataRange({volumeOf(1), volumeOf(2)}, {0.0, 1.0});
    weak = seriesHistogramOf(scoped.step(0));
    kept = scoped.step(1);
  }
  EXPECT_FALSE(weak.expired());
  EXPECT_DOUBLE_EQ(seriesHistogramOf(kept)->get().total(), 64.0);  // the step gone is not counted
  kept.reset();
  EXPECT_TRUE(weak.expired());
}

TEST(AutoOpacity, ARegionOfInterestChoosesTheThresholdFromItsVoxels) {
  // 8 x 8 x 1: the left half dark (10) with a bright bar (200) in x = 2,
  // the right half mid (120) with a brighter bar (250) in x = 6.
  std::vector<std::byte> bytes(64);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      bytes[y * 8 + x] = std::byte{static_cast<std::uint8_t>(x == 2 ? 200 : x == 6 ? 250 : x < 4 ? 10 : 120)};
  auto volume = std::make_shared<Volume>(glm::ivec3(8, 8, 1), VoxelType::UInt8, bytes);
  const VolumeSequence seq = VolumeSequence::withSharedDataRange({volume}, {0.0});
  // The box holds the voxels whose centres lie in it: x = 0..3 of the left half.
  EXPECT_DOUBLE_EQ(histogramOf(*seq.step(0), {0.0f, 0.0f, 0.0f}, {0.5f, 1.0f, 1.0f}).total(), 32.0);
  EXPECT_DOUBLE_EQ(histogramOf(*seq.step(0), {0.0f, 0.0f, 0.0f}, {0.1f, 1.0f, 1.0f}).total(), 8.0);  // x = 0 (centre 1/16)
  EXPECT_DOUBLE_EQ(histogramOf(*seq.step(0), {0.0f, 0.0f, 0.0f}, {0.05f, 1.0f, 1.0f}).total(), 0.0);
  EXPECT_DOUBLE_EQ(autoHistogram(seq.step(0), {0.5f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}).total(), 32.0);

  AutoOpacity opacity;
  opacity.properties()[0]->fromJson("auto");
  const float whole = opacity.threshold(seq.step(0));
  opacity.setRoi({0.5f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f});  // the right half only
  EXPECT_TRUE(opacity.hasRoi());
  const float right = opacity.threshold(seq.step(0));
  // Normalised over 10..250: the right half splits between 120 and 250.
  const auto level = [](float t) { return 10.0f + t * 240.0f; };
  EXPECT_GT(level(right), 120.0f);
  EXPECT_LT(level(right), 250.0f);
  EXPECT_NE(right, whole);
  TransferFunctionProperty tf("tf", "TF", TransferFunction::preset("grayscale"));
  opacity.mark(tf);
  ASSERT_TRUE(tf.mark().has_value());
  EXPECT_FLOAT_EQ(*tf.mark(), right);
  EXPECT_NE(tf.markLabel().find("region"), std::string::npos);
  opacity.properties()[0]->fromJson("transfer_function");
  opacity.mark(tf);
  EXPECT_FALSE(tf.mark().has_value());
}

TEST(SliceRendererLayout, PixelsAndModelPointsMapBothWays) {
  auto volume = std::make_shared<Volume>(glm::ivec3(20, 10, 4), VoxelType::UInt8, std::vector<std::byte>(800));
  SliceSettings s;
  s.region = {0.25f, 0.0f, 1.0f, 1.0f};
  const glm::ivec2 size(200, 200);  // letterboxed: the region is 15 x 10 voxels wide
  for (glm::vec3 m : {glm::vec3(0.3f, 0.2f, 0.5f), glm::vec3(0.9f, 0.8f, 0.5f)}) {
    const glm::vec2 p = pixelAt(*volume, s, size, m);
    const glm::vec3 back = modelPointAt(*volume, s, size, p);
    EXPECT_NEAR(back.x, m.x, 1e-4f);
    EXPECT_NEAR(back.y, m.y, 1e-4f);
  }
  // The region's left edge is the image's left edge (it is wider than high); v runs up.
  EXPECT_NEAR(pixelAt(*volume, s, size, {0.25f, 1.0f, 0.5f}).x, 0.0f, 1e-3f);
  EXPECT_LT(pixelAt(*volume, s, size, {0.5f, 1.0f, 0.5f}).y, pixelAt(*volume, s, size, {0.5f, 0.0f, 0.5f}).y);
}
