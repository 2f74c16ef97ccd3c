// Small golden images (64 x 64) of each RayCaster mode, over a Background,
// compared with processors/volume/tests/gl/golden/raycaster_<name>.png with a tolerance
// (llvmpipe on another CPU may round a few pixels differently).
//
// To regenerate the goldens after an intended change of the pictures:
//   VOXFLOW_UPDATE_GOLDEN=1 build/bin/gl_test_raycaster_golden
// then LOOK at processors/volume/tests/gl/golden/raycaster_*.png before committing them.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "volume/tests/gl/test_raycaster_support.h"
#include "volume/auto_opacity.h"
#include "voxflow/data/value_histogram.h"
#include "phantoms/phantom.h"

namespace voxflow::test {
namespace {

const std::filesystem::path kGoldenDir = std::filesystem::path(VOXFLOW_SOURCE_DIR) / "processors/volume/tests/gl/golden";

struct Difference {
  double mean = 0.0;          // mean absolute difference per channel, in 1/255
  int max = 0;                // largest, in 1/255
  double fractionOver16 = 0;  // of pixels with a channel off by more than 16/255
};

Difference compare(const Image& a, const Image& b) {
  const auto x = a.rgba8(), y = b.rgba8();
  Difference d;
  if (x.size() != y.size()) return {255.0, 255, 1.0};
  long sum = 0;
  int over = 0;
  for (std::size_t p = 0; p < x.size(); p += 4) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(x[p + c]) - int(y[p + c])));
    for (int c = 0; c < 4; ++c) sum += std::abs(int(x[p + c]) - int(y[p + c]));
    d.max = std::max(d.max, worst);
    if (worst > 16) ++over;
  }
  d.mean = static_cast<double>(sum) / static_cast<double>(x.size());
  d.fractionOver16 = static_cast<double>(over) / static_cast<double>(x.size() / 4);
  return d;
}

class RayCasterGolden : public RayCasterGlTest {
 protected:
  // The golf ball at step 3 as an isosurface, close up (both shading goldens).
  void buildIsoGolfBall() {
    build(makePhantom(Phantom::GolfBall, 64).step(3), 64, true);
    Camera c;
    c.eye = {0.0f, 0.0f, 150.0f};
    set("camera", c);
    set("mode", "iso");
    set("iso_value", 0.4f);
  }
  void checkGolden(const std::string& name) {
    auto image = render();
    ASSERT_TRUE(image);
    const auto file = kGoldenDir / ("raycaster_" + name + ".png");
    if (std::getenv("VOXFLOW_UPDATE_GOLDEN")) {
      std::filesystem::create_directories(kGoldenDir);
      writePng(*image, file);
      std::printf("wrote %s\n", file.c_str());
      return;
    }
    ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing; see the top of this file";
    const Difference d = compare(*image, readPng(file));
    std::printf("%s: mean %.3f/255, max %d/255, %.2f%% of pixels off by > 16/255\n", name.c_str(), d.mean, d.max,
                100.0 * d.fractionOver16);
    EXPECT_LE(d.mean, 2.0) << name;
    EXPECT_LE(d.fractionOver16, 0.02) << name;
    if (HasFailure()) writePng(*image, std::filesystem::temp_directory_path() / ("raycaster_" + name + ".actual.png"));
  }
};

TEST_F(RayCasterGolden, DvrHeart) {
  build(makePhantom(Phantom::Heart, 64).step(0), 64, true);
  Camera c;
  c.eye = {0.0f, 60.0f, 800.0f};
  set("camera", c);
  checkGolden("dvr_heart");
}

TEST_F(RayCasterGolden, MipVessels) {
  build(makePhantom(Phantom::Vessels, 64).step(0), 64, true);
  set("mode", "mip");
  checkGolden("mip_vessels");
}

TEST_F(RayCasterGolden, IsoGolfBallPhong) {
  buildIsoGolfBall();
  checkGolden("iso_golfball_phong");
}

TEST_F(RayCasterGolden, IsoGolfBallTone) {
  buildIsoGolfBall();
  set("shading", "tone");
  checkGolden("iso_golfball_tone");
}

TEST_F(RayCasterGolden, DvrVesselsClippedWithHighlight) {
  build(makePhantom(Phantom::Vessels, 64).step(0), 64, true);
  Camera c;
  c.eye = {250.0f, 80.0f, 300.0f};
  set("camera", c);
  set("clip_enabled", true);
  set("clip_plane", {0.0f, 0.0f, -1.0f, 0.0f});  // keeps z <= 0: the back half
  set("plane_highlight", true);
  set("plane_highlight_thickness", 3.0f);
  checkGolden("dvr_vessels_clip_highlight");
}

}  // namespace
}  // namespace voxflow::test

namespace voxflow::test {
namespace {

// Automatic opacity (auto_opacity.h) is the same picture as writing its
// result by hand: in iso mode the series' Otsu threshold as the iso value,
// in DVR the transfer function with the step opacity at that threshold.
class RayCasterAutoOpacity : public RayCasterGlTest {};

TEST_F(RayCasterAutoOpacity, IsoTakesTheSeriesThresholdAsItsIsoValue) {
  const VolumeSequence heart = makePhantom(Phantom::Heart, 48);
  const float otsu = otsuThreshold(autoHistogram(heart.step(2)));
  build(heart.step(2), 48, true);
  set("mode", "iso");
  set("opacity", "auto");
  const auto automatic = render();
  set("opacity", "transfer_function");
  set("iso_value", otsu);
  const auto byHand = render();
  ASSERT_TRUE(automatic && byHand);
  EXPECT_EQ(automatic->rgba8(), byHand->rgba8());
  // And it shows something: the threshold is not above the data.
  int lit = 0;
  for (const auto& c : automatic->colors()) lit += c.r > 0.05f;
  EXPECT_GT(lit, 100);
}

TEST_F(RayCasterAutoOpacity, DvrUsesTheStepOpacityOfTheTransferFunction) {
  const VolumeSequence heart = makePhantom(Phantom::Heart, 48);
  const float otsu = otsuThreshold(autoHistogram(heart.step(0)));
  build(heart.step(0), 48, true);
  const auto plain = render()->rgba8();
  set("opacity", "auto");
  const auto automatic = render();
  EXPECT_NE(automatic->rgba8(), plain);  // the phantom preset's ramp is not a step
  set("opacity", "transfer_function");
  set("transfer_function", nlohmann::json(withStepOpacity(TransferFunction::preset("phantom"), otsu)));
  const auto byHand = render();
  ASSERT_TRUE(automatic && byHand);
  EXPECT_EQ(automatic->rgba8(), byHand->rgba8());
}

}  // namespace
}  // namespace voxflow::test
