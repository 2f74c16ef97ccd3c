// RayCaster MIP, measured against the CPU on the vessel phantom:
//  - rays exactly along an axis through voxel centres, one sample per voxel
//    (so every sample is a voxel centre): the MIP is the maximum of the
//    voxel column, within 1/255;
//  - whole images along -z and -x (perspective rays, any sampling rate): the
//    MIP equals the maximum of the same voxels sampled trilinearly on the
//    CPU at the same points of the same rays, within 1/255 plus 1/255 for
//    llvmpipe's 8-bit texture filtering (8-bit weights and result); the
//    depth is that of a sample holding the maximum.
//  - MinIP (mode minip) the same way, of the inverted phantom (bright
//    tissue, dark vessels): the minimum of the same samples, and 1 - the
//    MIP of the phantom.
#include <cstdio>
#include <cstring>

#include "volume/tests/gl/test_raycaster_support.h"
#include "phantoms/phantom.h"

namespace voxflow::test {
namespace {

struct Reference {
  double maximum = 0.0;
  double depthAtFirstMaximum = -1.0;  // world distance
};

// sign 1: the maximum along the ray; -1: the minimum (its "maximum" field).
Reference cpuMip(const Volume& v, const PixelRay& ray, double step, double sign) {
  Reference r;
  if (!ray.hits()) return r;
  const int steps = static_cast<int>(std::ceil((ray.tExit - ray.tEnter) / step - 0.5));
  r.maximum = -2.0;
  for (int i = 0; i < steps; ++i) {
    const double t = ray.tEnter + (i + 0.5) * step;
    const double value = sign * trilinear(v, ray.modelAt(t));
    if (value > r.maximum) {
      r.maximum = value;
      r.depthAtFirstMaximum = t;
    }
  }
  if (steps == 0) return Reference{};
  r.maximum *= sign;
  return r;
}

// 255 - each voxel of a uint8 volume.
std::shared_ptr<const Volume> inverted(const Volume& v) {
  std::vector<std::byte> bytes(v.bytes().begin(), v.bytes().end());
  for (std::byte& b : bytes) b = std::byte(255 - std::to_integer<int>(b));
  auto out = std::make_shared<Volume>(v.dimensions(), v.voxelType(), std::move(bytes), v.spacing());
  out->setModelToWorld(v.modelToWorld());
  return out;
}

class RayCasterMip : public RayCasterGlTest {
 protected:
  // minimum: MinIP (the volume's minimum along each ray), else MIP.
  void checkAgainstCpu(const Camera& camera, float rate, bool minimum = false) {
    const auto volume = source_->volume;
    set("camera", camera);
    set("sampling_rate", rate);
    auto image = render();
    ASSERT_TRUE(image);
    const int n = image->width();
    const double step = RayCaster::stepLength(volume->modelToWorld(), volume->dimensions(), rate);
    const double tolerance = 2.0 / 255.0;
    double worst = 0.0;
    int hits = 0, full = 0;
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const PixelRay ray = pixelRay(camera, *volume, x, y, n, n);
        const Reference ref = cpuMip(*volume, ray, step, minimum ? -1.0 : 1.0);
        const glm::vec4 c = image->color(x, y);
        const double error = std::abs(c.a - ref.maximum);
        worst = std::max(worst, error);
        ASSERT_LE(error, tolerance) << "pixel " << x << "," << y << ": GPU " << c.a << ", CPU " << ref.maximum;
        EXPECT_NEAR(c.r, c.a, 1e-3);  // white: premultiplied grey = maximum
        if (minimum && ray.hits() && ref.maximum < 0.9) {
          ++hits;
          if (ref.maximum < 0.001) ++full;
          // The depth is that of a sample holding the minimum, where the
          // minimum is visible (a transparent pixel has depth 1).
          const double t = image->worldDepth(image->depth(x, y));
          if (c.a > 0.02f) {
            EXPECT_LE(trilinear(*volume, ray.modelAt(t)), ref.maximum + 2.5 / 255.0 + 0.02)
                << "pixel " << x << "," << y << " depth " << t;
          }
        } else if (!minimum && ref.maximum > 0.1) {
          ++hits;
          if (ref.maximum > 0.999) ++full;
          // The depth is that of a sample holding the maximum.
          const double t = image->worldDepth(image->depth(x, y));
          EXPECT_GE(trilinear(*volume, ray.modelAt(t)), ref.maximum - 2.5 / 255.0 - 0.02)
              << "pixel " << x << "," << y << " depth " << t;
        } else if (ref.maximum == 0.0) {
          EXPECT_EQ(c.a, 0.0f);
          EXPECT_EQ(image->depth(x, y), 1.0f);
        }
      }
    }
    EXPECT_GT(hits, n * n / 20) << "the vessels should cover part of the view";
    EXPECT_GT(full, 10) << "rays along a vessel see its full intensity";
    RecordProperty("worst_error_in_255ths", std::to_string(worst * 255.0));
    std::printf(minimum ? "MinIP vs CPU: worst error %.3f/255 over %d x %d pixels\n" : "MIP vs CPU: worst error %.3f/255 over %d x %d pixels\n", worst * 255.0, n, n);
  }
};

TEST_F(RayCasterMip, AlongMinusZEqualsTheCpuMaximumOfTheSameVoxels) {
  build(makePhantom(Phantom::Vessels, 64).step(0), 64);
  set("mode", "mip");
  set("transfer_function", whiteRampTf());
  checkAgainstCpu(axialCamera(2000.0f, 120.0f), 1.0f);
}

TEST_F(RayCasterMip, AlongMinusXAndAtAnotherSamplingRate) {
  build(makePhantom(Phantom::Vessels, 64).step(0), 64);
  set("mode", "mip");
  set("transfer_function", whiteRampTf());
  Camera side = axialCamera(2000.0f, 120.0f);
  side.eye = {2000.0f, 0.0f, 0.0f};
  checkAgainstCpu(side, 3.0f);
}

TEST_F(RayCasterMip, MinIpOfTheInvertedVesselsIsTheCpuMinimumAndOneMinusTheMip) {
  const auto vessels = makePhantom(Phantom::Vessels, 64).step(0);
  ASSERT_EQ(vessels->voxelType(), VoxelType::UInt8);
  const Camera camera = axialCamera(2000.0f, 120.0f);
  build(vessels, 64);
  set("mode", "mip");
  set("transfer_function", whiteRampTf());
  set("camera", camera);
  set("sampling_rate", 1.0f);
  const auto mip = render();
  ASSERT_TRUE(mip);
  const Image mipImage = *mip;

  build(inverted(*vessels), 64);
  set("mode", "minip");
  set("transfer_function", whiteRampTf());
  checkAgainstCpu(camera, 1.0f, true);
  const auto minip = render();
  ASSERT_TRUE(minip);
  // Both pictures look at the same voxels: min(255 - v) = 255 - max(v).
  int dark = 0;
  for (int y = 0; y < minip->height(); ++y)
    for (int x = 0; x < minip->width(); ++x) {
      if (mipImage.depth(x, y) == 1.0f && mipImage.color(x, y).a == 0.0f) continue;  // the ray missed the volume
      EXPECT_NEAR(minip->color(x, y).a, 1.0f - mipImage.color(x, y).a, 1.5 / 255.0) << x << "," << y;
      dark += minip->color(x, y).a < 0.5f;
    }
  EXPECT_GT(dark, 100) << "the vessels show dark";
}

TEST_F(RayCasterMip, AxisAlignedRaysThroughVoxelCentresSeeTheColumnMaximum) {
  // A 1x1 image's only ray is the camera's axis. Centring the camera on a
  // voxel column makes that ray run exactly down the column, and at one
  // sample per voxel from the front face every sample is a voxel centre.
  const auto volume = makePhantom(Phantom::Vessels, 64).step(0);
  build(volume, 1);
  set("mode", "mip");
  set("transfer_function", whiteRampTf());
  set("sampling_rate", 1.0f);
  const float voxel = volume->spacing().x;
  const glm::ivec3 n = volume->dimensions();
  int compared = 0, nonZero = 0;
  double worst = 0.0;
  for (int row : {19, 45}) {  // the second crosses the three vessels of the depth probe
    for (int x = 0; x < n.x; ++x) {
      const glm::vec2 world = (glm::vec2(x, row) + 0.5f) * voxel - 0.5f * glm::vec2(volume->worldExtent());
      Camera c;
      c.eye = {world.x, world.y, 300.0f};
      c.center = {world.x, world.y, 0.0f};
      set("camera", c);
      auto image = render();
      ASSERT_TRUE(image);
      double columnMax = 0.0;
      for (int z = 0; z < n.z; ++z) columnMax = std::max(columnMax, double(volume->normalizedAt(x, row, z)));
      EXPECT_NEAR(image->color(0, 0).a, columnMax, 1.0 / 255.0) << "column " << x << "," << row;
      worst = std::max(worst, std::abs(image->color(0, 0).a - columnMax));
      ++compared;
      if (columnMax > 0.0) ++nonZero;
    }
  }
  std::printf("MIP vs voxel column maximum: worst error %.3f/255 over %d columns\n", worst * 255.0, compared);
  EXPECT_EQ(compared, 128);
  EXPECT_GT(nonZero, 10);
}

}  // namespace
}  // namespace voxflow::test
