// RayCaster depth, measured on a sphere of known centre and radius (a smooth
// float32 field, value 0.5 on the sphere, growing inwards, on an anisotropic
// grid): the isosurface depth is the analytic first hit of each pixel's ray;
// DVR with an opaque transfer function has its depth there too, MIP the
// depth of the point nearest the centre; a camera inside the volume, and
// inside the sphere, renders correctly; clipping leaves a cap at the plane
// and the plane highlight paints it.
#include <cstdio>

#include "volume/tests/gl/test_raycaster_support.h"

namespace voxflow::test {
namespace {

const glm::vec3 kCentre{10.0f, -6.0f, 8.0f};
const float kRadius = 36.0f;

struct SphereHit {
  bool hit = false;
  double tNear = 0.0, tFar = 0.0;  // world distances along the ray
};

SphereHit intersect(const PixelRay& ray, glm::dvec3 centre = glm::dvec3(kCentre), double radius = kRadius) {
  const glm::dvec3 oc = ray.eye - centre;
  const double b = glm::dot(oc, ray.dir);
  const double c = glm::dot(oc, oc) - radius * radius;
  const double disc = b * b - c;
  if (disc <= 0.0) return {};
  return {true, -b - std::sqrt(disc), -b + std::sqrt(disc)};
}

class RayCasterDepth : public RayCasterGlTest {
 protected:
  void SetUp() override {
    RayCasterGlTest::SetUp();
    volume_ = floatVolume({64, 64, 52}, {2.0f, 2.0f, 2.5f},
                          [](glm::vec3 p) { return 0.5f + (kRadius - glm::length(p - kCentre)) / 60.0f; });
    const glm::dvec2 range = volume_->valueRange();
    isoNormalized_ = static_cast<float>((0.5 - range.x) / (range.y - range.x));
    build(volume_, 64);
    set("mode", "iso");
    set("iso_value", isoNormalized_);
  }

  // Compares the first-hit depth of every pixel with the analytic sphere;
  // returns the worst difference (mm). The tolerance is for a ray meeting
  // the surface head-on; a ray meeting it at angle theta from the normal
  // gets tolerance / cos(theta) (a small error of the field moves the hit
  // along the ray by that much more), and rays more grazing than
  // cos(theta) = 0.3 are not compared.
  double checkIsoDepth(const Camera& camera, double tolerance) {
    set("camera", camera);
    auto image = render();
    if (!image) return 1e9;
    const int n = image->width();
    double worst = 0.0;
    int hits = 0, misses = 0;
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const PixelRay ray = pixelRay(camera, *volume_, x, y, n, n);
        const SphereHit s = intersect(ray);
        const double cosTheta = s.hit ? (s.tFar - s.tNear) / (2.0 * kRadius) : 0.0;
        if (s.hit && cosTheta > 0.3 && s.tNear > ray.tEnter) {
          ++hits;
          EXPECT_EQ(image->color(x, y).a, 1.0f) << x << "," << y;
          const double error = std::abs(image->worldDepth(image->depth(x, y)) - s.tNear);
          worst = std::max(worst, error * cosTheta);
          EXPECT_LE(error, tolerance / cosTheta) << "pixel " << x << "," << y << " expected " << s.tNear;
        } else if (!intersect(ray, glm::dvec3(kCentre), kRadius + 2.0).hit) {
          ++misses;
          EXPECT_EQ(image->color(x, y), glm::vec4(0.0f)) << x << "," << y;
          EXPECT_EQ(image->depth(x, y), 1.0f) << x << "," << y;
        }
      }
    }
    EXPECT_GT(hits, 100);
    std::printf("depth vs analytic sphere: worst %.4f mm (times cos theta) over %d hit pixels, %d misses checked\n",
                worst, hits, misses);
    return worst;
  }

  std::shared_ptr<const Volume> volume_;
  float isoNormalized_ = 0.5f;
};

TEST_F(RayCasterDepth, IsosurfaceDepthIsTheAnalyticFirstHit) {
  Camera camera;
  camera.eye = {0.0f, 0.0f, 300.0f};
  camera.fovY = 40.0f;
  checkIsoDepth(camera, 0.05);  // 1/40 voxel
  // The depth range is the volume's bounding sphere seen from the eye.
  const auto image = canvas_->image();
  const glm::vec3 half = 0.5f * volume_->worldExtent();
  EXPECT_NEAR(image->depthRange().x, 300.0f - glm::length(half), 1e-3);
  EXPECT_NEAR(image->depthRange().y, 300.0f + glm::length(half), 1e-3);
}

TEST_F(RayCasterDepth, IsosurfaceFromAnOffAxisViewpoint) {
  Camera camera;
  camera.eye = {-180.0f, 140.0f, 160.0f};
  camera.fovY = 35.0f;
  set("sampling_rate", 0.7f);
  checkIsoDepth(camera, 0.05);
}

TEST_F(RayCasterDepth, CameraInsideTheVolumeStartsAtTheNearPlane) {
  Camera camera;
  camera.eye = {0.0f, 0.0f, 60.0f};  // inside the box (z up to 65 mm), outside the sphere
  camera.center = {0.0f, 0.0f, 0.0f};
  camera.fovY = 90.0f;
  checkIsoDepth(camera, 0.05);
  const auto image = canvas_->image();
  EXPECT_FLOAT_EQ(image->depthRange().x, camera.nearPlane);
  for (const auto& c : image->colors())
    ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && c.a >= 0.0f && c.a <= 1.0f);
}

TEST_F(RayCasterDepth, CameraInsideTheSurfaceSeesACapAtTheNearPlane) {
  Camera camera;
  camera.eye = kCentre + glm::vec3(0.0f, 0.0f, 12.0f);
  camera.center = kCentre;
  camera.nearPlane = 2.0f;
  set("camera", camera);
  auto image = render();
  ASSERT_TRUE(image);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const PixelRay ray = pixelRay(camera, *volume_, x, y, 64, 64);
      ASSERT_EQ(image->color(x, y).a, 1.0f);
      ASSERT_TRUE(std::isfinite(image->color(x, y).r));
      EXPECT_NEAR(image->worldDepth(image->depth(x, y)), ray.tEnter, 1e-3);  // = near / cos
    }
  }
}

TEST_F(RayCasterDepth, ClippingLeavesACapAtThePlaneAndTheHighlightPaintsIt) {
  Camera camera;
  camera.eye = {0.0f, 0.0f, 300.0f};
  camera.fovY = 40.0f;
  set("camera", camera);
  // Keep z <= centre.z: dot((0,0,-1), p) >= -centre.z.
  set("clip_enabled", true);
  set("clip_plane", {0.0f, 0.0f, -1.0f, -kCentre.z});
  auto check = [&](bool highlighted) {
    auto image = render();
    ASSERT_TRUE(image);
    int caps = 0;
    for (int y = 0; y < 64; ++y) {
      for (int x = 0; x < 64; ++x) {
        const PixelRay ray = pixelRay(camera, *volume_, x, y, 64, 64);
        const double tPlane = (ray.eye.z - kCentre.z) / -ray.dir.z;
        const glm::dvec3 onPlane = ray.eye + tPlane * ray.dir;
        if (glm::length(onPlane - glm::dvec3(kCentre)) > kRadius - 2.0) continue;
        ++caps;
        EXPECT_NEAR(image->worldDepth(image->depth(x, y)), tPlane, 0.02) << x << "," << y;
        const glm::vec4 c = image->color(x, y);
        if (highlighted) EXPECT_EQ(c, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)) << x << "," << y;
        else EXPECT_LT(c.r - c.g, 0.3f) << "not red without the highlight";
      }
    }
    EXPECT_GT(caps, 200);
  };
  check(false);
  set("plane_highlight", true);
  set("plane_highlight_thickness", 2.0f);
  check(true);
}

TEST_F(RayCasterDepth, DvrDepthIsWhereTheOpacityCrossesTheThreshold) {
  // Opaque from just above the iso value: the opacity jumps from 0 to 1 at
  // the sphere, so the threshold is crossed within a step of the surface.
  const float iso = isoNormalized_;
  set("mode", "dvr");
  set("transfer_function", nlohmann::json::array({{{"pos", 0.0}, {"color", {1, 1, 1, 0}}},
                                                  {{"pos", iso}, {"color", {1, 1, 1, 0}}},
                                                  {{"pos", std::min(1.0f, iso + 0.002f)}, {"color", {1, 1, 1, 1}}},
                                                  {{"pos", 1.0}, {"color", {1, 1, 1, 1}}}}));
  set("sampling_rate", 2.0f);
  Camera camera;
  camera.eye = {0.0f, 0.0f, 300.0f};
  camera.fovY = 40.0f;
  const double step = RayCaster::stepLength(volume_->modelToWorld(), volume_->dimensions(), 2.0f);
  checkIsoDepth(camera, 1.5 * step);
}

TEST_F(RayCasterDepth, MipDepthIsThatOfTheMaximum) {
  // The field falls off with the distance from the centre: the maximum along
  // a ray is at its point nearest the centre. The farther the ray passes from
  // the centre the flatter the maximum (the value changes by s^2 / 2d at s
  // from it), so only rays within 20 mm of the centre are compared, to 1.5 steps.
  set("mode", "mip");
  set("transfer_function", whiteRampTf());
  Camera camera;
  camera.eye = {0.0f, 0.0f, 300.0f};
  camera.fovY = 40.0f;
  set("camera", camera);
  auto image = render();
  ASSERT_TRUE(image);
  const double step = RayCaster::stepLength(volume_->modelToWorld(), volume_->dimensions(), 2.0f);
  int checked = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const PixelRay ray = pixelRay(camera, *volume_, x, y, 64, 64);
      const double nearest = glm::dot(glm::dvec3(kCentre) - ray.eye, ray.dir);
      if (!ray.hits() || glm::length(ray.eye + nearest * ray.dir - glm::dvec3(kCentre)) > 20.0) continue;
      EXPECT_NEAR(image->worldDepth(image->depth(x, y)), nearest, 1.5 * step) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

}  // namespace
}  // namespace voxflow::test
