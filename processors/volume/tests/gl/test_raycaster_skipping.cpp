// Empty-space skipping changes the speed, never the picture: for every mode,
// shading, clipping and highlight, on a sparse phantom (vessels), a dense one
// (heart) and a float volume of odd size and anisotropic voxels, seen along
// an axis and obliquely, the image with skip_empty_space equals the image
// without it (colour within 1/255, depth equal), while the map does let the
// rays skip bricks. And the map is rebuilt only when what decides it changes.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "volume/tests/gl/test_raycaster_support.h"
#include "phantoms/phantom.h"

namespace voxflow::test {
namespace {

struct Variant {
  std::string name;
  nlohmann::json settings;  // RayCaster properties
};

class RayCasterSkipping : public RayCasterGlTest {
 protected:
  // Renders `settings` with and without skipping and compares.
  void expectSamePicture(const Variant& v, const Camera& camera, float minSkippable) {
    SCOPED_TRACE(v.name);
    set("camera", camera);
    for (auto& [key, value] : v.settings.items()) set(key, value);
    set("skip_empty_space", false);
    const auto plain = render();
    set("skip_empty_space", true);
    const auto skipped = render();
    ASSERT_TRUE(plain && skipped);
    EXPECT_GE(raycaster_->skippableBrickFraction(), minSkippable) << "the map skips nothing: the test proves nothing";
    ASSERT_EQ(plain->size(), skipped->size());
    float worstColor = 0.0f, worstDepth = 0.0f;
    int visible = 0;
    for (std::size_t i = 0; i < plain->colors().size(); ++i) {
      const glm::vec4 d = glm::abs(plain->colors()[i] - skipped->colors()[i]);
      worstColor = std::max({worstColor, d.r, d.g, d.b, d.a});
      worstDepth = std::max(worstDepth, std::abs(plain->depths()[i] - skipped->depths()[i]));
      visible += plain->colors()[i].a > 0.05f ? 1 : 0;
    }
    EXPECT_LE(worstColor, 1.0f / 255.0f);
    EXPECT_LE(worstDepth, 1e-6f);
    EXPECT_GT(visible, 50) << "nothing was drawn: the comparison proves nothing";
  }

  void runAll(const std::shared_ptr<const Volume>& volume, float minSkippable) {
    build(volume, 96);
    const float extent = glm::length(volume->worldExtent());
    const Camera axial = axialCamera(2.0f * extent, 1.1f * extent);
    Camera oblique = axial;
    oblique.eye = glm::normalize(glm::vec3(0.6f, 0.45f, 0.66f)) * (2.0f * extent);
    oblique.up = {0.0f, 1.0f, 0.0f};
    const nlohmann::json obliquePlane = {0.3, -0.2, 0.93, 0.05 * extent};
    const std::vector<Variant> variants = {
        {"dvr phong", {{"mode", "dvr"}, {"shading", "phong"}}},
        {"dvr none", {{"mode", "dvr"}, {"shading", "none"}}},
        {"dvr tone, clipped, highlighted",
         {{"mode", "dvr"}, {"shading", "tone"}, {"clip_enabled", true}, {"clip_plane", obliquePlane},
          {"plane_highlight", true}}},
        {"mip", {{"mode", "mip"}, {"clip_enabled", false}, {"plane_highlight", false}}},
        {"mip clipped", {{"mode", "mip"}, {"clip_enabled", true}, {"clip_plane", obliquePlane}}},
        {"iso", {{"mode", "iso"}, {"iso_value", 0.5}, {"clip_enabled", false}}},
        {"iso clipped, highlighted",
         {{"mode", "iso"}, {"clip_enabled", true}, {"clip_plane", obliquePlane}, {"plane_highlight", true}}},
    };
    for (const Camera& camera : {axial, oblique})
      for (const auto& v : variants) expectSamePicture(v, camera, minSkippable);
  }
};

TEST_F(RayCasterSkipping, SparseVesselsLookTheSame) { runAll(makePhantom(Phantom::Vessels, 64).step(0), 0.3f); }

TEST_F(RayCasterSkipping, DenseHeartLooksTheSame) { runAll(makePhantom(Phantom::Heart, 64).step(0), 0.05f); }

TEST_F(RayCasterSkipping, OddFloatVolumeWithAnisotropicVoxelsLooksTheSame) {
  // A ball and a thin rod in empty space; 45 x 37 x 29 voxels, not a multiple of a brick.
  const auto volume = floatVolume({45, 37, 29}, {1.0f, 1.3f, 2.1f}, [](glm::vec3 p) {
    const float ball = glm::length(p - glm::vec3(8.0f, -4.0f, 5.0f)) < 9.0f ? 900.0f : 0.0f;
    const float rod = glm::length(glm::vec2(p.x + 12.0f, p.z)) < 2.5f ? 1500.0f : 0.0f;
    return std::max(ball, rod) - 200.0f;
  });
  runAll(volume, 0.3f);
}

TEST_F(RayCasterSkipping, TheMapFollowsTheTransferFunctionAndIsoValueNotTheCamera) {
  build(makePhantom(Phantom::Vessels, 64).step(0), 48);
  set("mode", "dvr");
  render();
  const int builds = raycaster_->emptySpaceBuildCount();
  EXPECT_GE(builds, 1);
  Camera c = raycaster_->property("camera")->toJson().get<Camera>();
  c.eye.x += 20.0f;
  set("camera", c);
  render();
  EXPECT_EQ(raycaster_->emptySpaceBuildCount(), builds) << "a camera move needs no new map";
  set("transfer_function", "grayscale");
  render();
  EXPECT_EQ(raycaster_->emptySpaceBuildCount(), builds + 1);
  // Grayscale is transparent only at 0: the vessels' empty background.
  const float grayscaleSkippable = raycaster_->skippableBrickFraction();
  set("mode", "iso");
  set("iso_value", 0.9);
  render();
  EXPECT_EQ(raycaster_->emptySpaceBuildCount(), builds + 2);
  EXPECT_GE(raycaster_->skippableBrickFraction(), grayscaleSkippable) << "a high iso value skips more";
  set("iso_value", 0.8);
  render();
  EXPECT_EQ(raycaster_->emptySpaceBuildCount(), builds + 3);
}

}  // namespace
}  // namespace voxflow::test
