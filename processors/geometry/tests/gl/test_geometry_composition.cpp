// Geometry and volume together, measured at known pixels:
//  - a mesh in front of an opaque volume sphere hides it (its colour, its
//    depth); one behind it is hidden (the volume's colour and depth; no
//    pixel of the mesh anywhere); a mesh inside a translucent volume stops
//    the rays where it is;
//  - one ClippingPlane cuts the volume and the mesh: the voxels on the
//    clipped side contribute nothing (the image equals that of a volume
//    whose clipped side is empty), and a cut closed mesh shows its cut face
//    in the plane.
#include <cstdio>

#include "volume/clipping_plane/clipping_plane.h"
#include "geometry/tests/gl/test_geometry_support.h"

namespace voxflow::test {
namespace {

const float kVolumeRadius = 30.0f;
constexpr int kSize = 96;

std::shared_ptr<const Volume> sphereVolume() {
  // 64^3 voxels of 2 mm: the volume spans +-64 mm; the field is 0.5 on the sphere.
  return floatVolume({64, 64, 64}, glm::vec3(2.0f),
                     [](glm::vec3 p) { return std::clamp(0.5f + (kVolumeRadius - glm::length(p)) / 60.0f, 0.0f, 1.0f); });
}

class Composition : public RayCasterGlTest {
 protected:
  // volume -> raycaster(geometry <- renderer <- mesh) -> canvas, one camera.
  void buildWithMesh(std::shared_ptr<const Volume> volume, std::shared_ptr<const Mesh> mesh) {
    build(std::move(volume), kSize);
    mesh_ = static_cast<GivenMesh*>(&net_->add(std::make_unique<GivenMesh>(std::move(mesh)), "mesh"));
    renderer_ = static_cast<GeometryRenderer*>(&net_->add(std::make_unique<GeometryRenderer>(), "renderer"));
    net_->connect("mesh.mesh", "renderer.mesh");
    net_->connect("renderer.image", "raycaster.geometry");
    camera_ = axialCamera(400.0f, 140.0f);
    set("camera", camera_);
    set(renderer_, "camera", camera_);
    set(renderer_, "shading", "none");
  }
  double worldDepthAt(const Image& image, int x, int y) const { return image.worldDepth(image.depth(x, y)); }

  GivenMesh* mesh_ = nullptr;
  GeometryRenderer* renderer_ = nullptr;
  Camera camera_;
};

const glm::vec4 kRed{1.0f, 0.0f, 0.0f, 1.0f};

TEST_F(Composition, MeshInFrontHidesTheVolume) {
  // The mesh (radius 10 at z = 45) is nearer the eye (at z = 400) than the
  // volume's isosurface (z = 30), inside the volume's box.
  buildWithMesh(sphereVolume(), meshOf({uvSphere({0, 0, 45}, 10.0f, kRed)}));
  set("mode", "iso");
  set("shading", "none");
  set("iso_value", 0.5);
  auto image = render();
  ASSERT_TRUE(image);
  const int c = kSize / 2;
  const glm::vec4 centre = image->color(c, c);
  EXPECT_NEAR(centre.r, 1.0, 1e-3);
  EXPECT_NEAR(centre.g, 0.0, 1e-3);
  const double expected = sphereHit(camera_, c, c, kSize, kSize, glm::dvec3(0, 0, 45), 10.0);
  EXPECT_NEAR(worldDepthAt(*image, c, c), expected, 0.3) << "the mesh's depth";
  // Beside the mesh, the volume's surface at its own depth.
  const int x = c + kSize / 4;   // 35 mm right at z = 0: outside both spheres
  const int x2 = c + kSize / 6;  // about 23 mm right: the volume's sphere only
  EXPECT_LT(image->color(x, c).a, 1e-3) << "background";
  const double volumeHit = sphereHit(camera_, x2, c, kSize, kSize, glm::dvec3(0.0), kVolumeRadius);
  ASSERT_GT(volumeHit, 0.0);
  // The isosurface's depth (2 mm voxels, a ray meeting it at about 50 degrees).
  EXPECT_NEAR(worldDepthAt(*image, x2, c), volumeHit, 2.0) << "the volume's depth beside the mesh";
  EXPECT_NEAR(image->color(x2, c).a, 1.0, 1e-3);
  EXPECT_LT(image->color(x2, c).r, 0.99) << "the volume's colour, not the red mesh's";
}

TEST_F(Composition, MeshBehindIsHidden) {
  buildWithMesh(sphereVolume(), meshOf({uvSphere({0, 0, -45}, 10.0f, kRed)}));
  set("mode", "iso");
  set("shading", "none");
  set("iso_value", 0.5);
  auto image = render();
  ASSERT_TRUE(image);
  // With the same settings and no mesh, the image is the same everywhere.
  const auto withMesh = *image;
  net_->disconnect(*net_->findOutport("renderer.image"), *net_->findInport("raycaster.geometry"));
  auto alone = render();
  ASSERT_TRUE(alone);
  int differing = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (glm::length(withMesh.color(x, y) - alone->color(x, y)) > 1e-3f) ++differing;
      if (withMesh.color(x, y).r > 0.99f && withMesh.color(x, y).g < 0.01f) ++differing;  // a red mesh pixel
    }
  EXPECT_EQ(differing, 0) << "pixels where the hidden mesh shows";
  const int c = kSize / 2;
  const double volumeHit = sphereHit(camera_, c, c, kSize, kSize, glm::dvec3(0.0), kVolumeRadius);
  EXPECT_NEAR(withMesh.worldDepth(withMesh.depth(c, c)), volumeHit, 1.0);
}

TEST_F(Composition, MeshInsideATranslucentVolumeStopsTheRays) {
  // DVR, white at opacity 0.05 per voxel: the colour in front of an
  // opaque mesh at the centre is only what lies between the eye and the mesh.
  // (A last slab of 0 gives the volume a value range; the TF is flat anyway.)
  auto volume = floatVolume({64, 64, 64}, glm::vec3(2.0f), [](glm::vec3 p) { return p.x > 62.0f ? 0.0f : 1.0f; });
  buildWithMesh(volume, meshOf({uvSphere({0, 0, 0}, 20.0f, glm::vec4(0, 0, 1, 1))}));
  set("mode", "dvr");
  set("shading", "none");
  set("transfer_function", nlohmann::json::array({{{"pos", 0.0}, {"color", {1.0, 1.0, 1.0, 0.05}}},
                                                  {{"pos", 1.0}, {"color", {1.0, 1.0, 1.0, 0.05}}}}));
  auto image = render();
  ASSERT_TRUE(image);
  const int c = kSize / 2;
  // From the volume's front (z = 64) to the mesh (z = 20): 44 mm = 22 voxels of opacity 0.05.
  const double gathered = 1.0 - std::pow(0.95, 22.0);
  const glm::vec4 px = image->color(c, c);
  std::printf("inside: white gathered in front of the mesh %.3f (expected %.3f)\n", px.r, gathered);
  EXPECT_NEAR(px.a, 1.0, 1e-3);
  EXPECT_NEAR(px.r, gathered, 0.03) << "white gathered in front of the mesh only";
  EXPECT_NEAR(px.b, 1.0, 1e-2) << "the rest is the mesh's blue";
  // Without the mesh the ray gathers the whole 128 mm: far more.
  net_->disconnect(*net_->findOutport("renderer.image"), *net_->findInport("raycaster.geometry"));
  auto alone = render();
  ASSERT_TRUE(alone);
  EXPECT_NEAR(alone->color(c, c).r, 1.0 - std::pow(0.95, 64.0), 0.03);
}

class Clipping : public Composition {
 protected:
  ClippingPlane* addPlane(glm::vec3 point, glm::vec3 normal) {
    auto* plane = static_cast<ClippingPlane*>(&net_->add(std::make_unique<ClippingPlane>(), "plane"));
    set(plane, "point", nlohmann::json::array({point.x, point.y, point.z}));
    set(plane, "normal", nlohmann::json::array({normal.x, normal.y, normal.z}));
    net_->connect("plane.plane", "raycaster.clip");
    return plane;
  }
};

TEST_F(Clipping, VoxelsOnTheClippedSideContributeNothing) {
  // Bright noise fills x < 0; a sphere sits at x > 0. The plane x = 0 keeps x >= 0.
  auto value = [](glm::vec3 p, bool emptyLeft) {
    if (p.x < -2.0f) {  // the clipped side, beyond the one voxel that interpolation reaches across
      if (emptyLeft) return 0.0f;
      const float h = std::sin(p.x * 12.9898f + p.y * 78.233f + p.z * 37.719f) * 43758.5453f;
      return 0.5f + 0.5f * (h - std::floor(h));
    }
    return std::clamp(0.5f + (20.0f - glm::length(p - glm::vec3(25, 0, 0))) / 20.0f, 0.0f, 1.0f);
  };
  for (const char* mode : {"mip", "dvr"}) {
    auto noisy = floatVolume({64, 64, 64}, glm::vec3(2.0f), [&](glm::vec3 p) { return value(p, false); });
    auto empty = floatVolume({64, 64, 64}, glm::vec3(2.0f), [&](glm::vec3 p) { return value(p, true); });
    build(noisy, kSize);
    addPlane({0, 0, 0}, {1, 0, 0});
    const Camera cam = [] {
      Camera c = axialCamera(400.0f, 140.0f);
      c.eye = {-250.0f, 60.0f, 300.0f};  // oblique: rays cross the plane
      return c;
    }();
    set("camera", cam);
    set("mode", mode);
    set("shading", "none");
    auto clipped = render();
    ASSERT_TRUE(clipped);
    const Image a = *clipped;
    source_->setVolume(empty);
    auto reference = render();
    ASSERT_TRUE(reference);
    float worst = 0.0f;
    int covered = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        worst = std::max(worst, glm::length(a.color(x, y) - reference->color(x, y)));
        if (a.color(x, y).a > 0.1f) ++covered;
      }
    std::printf("%s: clipped noisy volume vs empty clipped side: worst colour difference %.2e, %d covered pixels\n",
                mode, worst, covered);
    // The packed values of the two volumes differ in 16-bit rounding only (the value range is the same).
    EXPECT_LT(worst, 2e-3f) << mode;
    EXPECT_GT(covered, 200) << mode << ": the kept sphere is drawn";
  }
}

TEST_F(Clipping, OnePlaneCutsVolumeAndMeshAndTheMeshShowsItsCutFace) {
  // A mesh sphere (radius 20) in an empty volume, cut by the plane z = 0
  // keeping z <= 0 (the far half): looking along -z into the cut, the
  // camera sees the cut face, in the plane, in cut_color.
  auto volume = floatVolume({32, 32, 32}, glm::vec3(4.0f), [](glm::vec3) { return 0.0f; });
  buildWithMesh(volume, meshOf({uvSphere({0, 0, 0}, 20.0f, glm::vec4(0.9f, 0.9f, 0.9f, 1.0f))}));
  addPlane({0, 0, 0}, {0, 0, -1});
  net_->connect("plane.plane", "renderer.clip");
  set(renderer_, "cut_color", nlohmann::json::array({0.0, 1.0, 0.0, 1.0}));
  auto image = render();
  ASSERT_TRUE(image);
  const int c = kSize / 2;
  const glm::vec4 centre = image->color(c, c);
  EXPECT_NEAR(centre.g, 1.0, 1e-3) << "the cut face";
  EXPECT_NEAR(centre.r, 0.0, 1e-3);
  // The plane z = 0 is 400 mm from the eye along the centre ray.
  EXPECT_NEAR(worldDepthAt(*image, c, c), 400.0, 0.1);
  // Moving the plane out of the sphere (keeping z <= 30): the whole sphere, uncut, its front at 380.
  auto* plane = static_cast<ClippingPlane*>(net_->find("plane"));
  set(plane, "point", nlohmann::json::array({0.0, 0.0, 30.0}));
  image = render();
  ASSERT_TRUE(image);
  EXPECT_NEAR(image->color(c, c).r, 0.9, 1e-3);
  EXPECT_NEAR(worldDepthAt(*image, c, c), 380.0, 0.3);
}

}  // namespace
}  // namespace voxflow::test
