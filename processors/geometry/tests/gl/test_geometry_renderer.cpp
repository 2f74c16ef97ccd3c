// GeometryRenderer on a sphere of known centre and radius: tone shading
// colours the side facing the light warm and the side facing away cool
// (the Gooch formula's colours at the pixels' normals); the depth of each
// pixel is the sphere's analytic first hit in the RayCaster's convention
// (distance from the eye along the ray, normalised by the image's range);
// Phong is not tone; a translucent part blends but leaves the depth; moving
// the camera uploads nothing.
#include <cstdio>

#include "geometry/tests/gl/test_geometry_support.h"

namespace voxflow::test {
namespace {

const glm::vec3 kCentre{5.0f, -3.0f, 2.0f};
const float kRadius = 40.0f;

class GeometryRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = gl::createHeadlessContext();
    ctx_.gl = context_.get();
    ctx_.volumeTextures = &textures_;
    net_ = std::make_unique<Network>();
    source_ = static_cast<GivenMesh*>(&net_->add(std::make_unique<GivenMesh>(meshOf({uvSphere(kCentre, kRadius, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f))})), "source"));
    renderer_ = static_cast<GeometryRenderer*>(&net_->add(std::make_unique<GeometryRenderer>(), "renderer"));
    canvas_ = static_cast<Canvas*>(&net_->add(std::make_unique<Canvas>(), "canvas"));
    net_->connect("source.mesh", "renderer.mesh");
    net_->connect("renderer.image", "canvas.image");
    canvas_->setSize({kSize, kSize});
    evaluator_ = std::make_unique<Evaluator>(*net_);
    camera_ = axialCamera(300.0f, 100.0f);
    camera_.center = kCentre;
    camera_.eye = kCentre + glm::vec3(0.0f, 0.0f, 300.0f);
    set("camera", camera_);
  }
  void TearDown() override {
    net_.reset();
    textures_.clear();
  }
  void set(const std::string& id, const nlohmann::json& v) {
    auto err = renderer_->property(id)->fromJson(v);
    ASSERT_FALSE(err.has_value()) << *err;
  }
  std::shared_ptr<const Image> render() {
    evaluator_->evaluate(ctx_);
    EXPECT_TRUE(renderer_->status().isReady()) << renderer_->status().toString();
    return canvas_->image();
  }
  // The pixel whose ray passes closest to the sphere point in direction d (world).
  glm::ivec2 pixelOf(glm::vec3 d) const {
    const glm::vec3 p = kCentre + kRadius * d;
    const glm::vec4 clip = camera_.projection(1.0f) * camera_.view() * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {static_cast<int>((ndc.x * 0.5f + 0.5f) * kSize), static_cast<int>((0.5f - ndc.y * 0.5f) * kSize)};
  }

  static constexpr int kSize = 128;
  std::unique_ptr<gl::Context> context_;
  gl::VolumeTextures textures_;
  EvaluationContext ctx_;
  std::unique_ptr<Network> net_;
  std::unique_ptr<Evaluator> evaluator_;
  GivenMesh* source_ = nullptr;
  GeometryRenderer* renderer_ = nullptr;
  Canvas* canvas_ = nullptr;
  Camera camera_;
};

// The Gooch tone of shadeSurface (raycaster/shading.glsl) for colour c.
glm::vec3 tone(glm::vec3 c, glm::vec3 n, glm::vec3 l, glm::vec3 h) {
  const float t = 0.5f + 0.5f * glm::dot(n, l);
  const glm::vec3 cool = glm::vec3(0.0f, 0.0f, 0.45f) + 0.45f * c;
  const glm::vec3 warm = glm::vec3(0.45f, 0.4f, 0.0f) + 0.65f * c;
  return glm::mix(cool, warm, t) + glm::vec3(0.25f * std::pow(std::max(glm::dot(n, h), 0.0f), 32.0f));
}

TEST_F(GeometryRendererTest, ToneShadingIsWarmTowardsTheLightAndCoolAway) {
  set("shading", "tone");
  set("light_direction", nlohmann::json::array({1.0, 0.0, 0.0}));  // from the viewer's right
  auto image = render();
  ASSERT_TRUE(image);
  const glm::vec3 light(1.0f, 0.0f, 0.0f);
  for (const float side : {1.0f, -1.0f}) {
    const glm::vec3 n = glm::normalize(glm::vec3(0.85f * side, 0.0f, std::sqrt(1.0f - 0.85f * 0.85f)));
    const glm::ivec2 px = pixelOf(n);
    const glm::vec4 c = image->color(px.x, px.y);
    ASSERT_NEAR(c.a, 1.0, 1e-3) << px.x << "," << px.y;
    // The normal of the sphere where this pixel's ray meets it.
    const double t = sphereHit(camera_, px.x, px.y, kSize, kSize, glm::dvec3(kCentre), kRadius);
    ASSERT_GT(t, 0.0);
    const glm::vec3 dir = camera_.rayDirection({(px.x + 0.5f) / kSize, (px.y + 0.5f) / kSize}, 1.0f);
    const glm::vec3 hitNormal = glm::normalize(camera_.eye + float(t) * dir - kCentre);
    const glm::vec3 expected = tone(glm::vec3(0.5f), hitNormal, light, glm::normalize(light - dir));
    std::printf("side %+.0f pixel (%d,%d): rgb (%.3f %.3f %.3f), formula (%.3f %.3f %.3f)\n", side, px.x, px.y, c.r,
                c.g, c.b, expected.r, expected.g, expected.b);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected[k], 0.03) << "channel " << k << " side " << side;
    if (side > 0) {
      EXPECT_GT(c.r, c.b + 0.3f) << "the lit side is warm (yellow: red and green over blue)";
      EXPECT_GT(c.g, c.b + 0.3f);
    } else {
      EXPECT_GT(c.b, c.r + 0.3f) << "the unlit side is cool (blue)";
    }
  }
}

TEST_F(GeometryRendererTest, PhongIsNotTone) {
  set("shading", "phong");
  set("light_direction", nlohmann::json::array({-1.0, 0.0, 0.0}));
  auto image = render();
  ASSERT_TRUE(image);
  // Grey stays grey: no channel is pushed towards yellow or blue.
  const glm::vec4 c = image->color(kSize / 2, kSize / 2);
  EXPECT_NEAR(c.r, c.b, 1e-3);
  EXPECT_NEAR(c.g, c.b, 1e-3);
}

TEST_F(GeometryRendererTest, DepthIsTheSpheresFirstHitInTheRayCastersConvention) {
  auto image = render();
  ASSERT_TRUE(image);
  const glm::vec2 range = image->depthRange();
  // The range is the sphere around the meshes' bounding box: radius 40 sqrt(3).
  EXPECT_NEAR(range.x, 300.0 - kRadius * std::sqrt(3.0), 0.01);
  EXPECT_NEAR(range.y, 300.0 + kRadius * std::sqrt(3.0), 0.01);
  double worst = 0.0;
  int hits = 0, background = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double t = sphereHit(camera_, x, y, kSize, kSize, glm::dvec3(kCentre), kRadius);
      const float d = image->depth(x, y);
      // Pixels whose ray grazes the silhouette may go either way.
      const double tInner = sphereHit(camera_, x, y, kSize, kSize, glm::dvec3(kCentre), kRadius - 1.0);
      const double tOuter = sphereHit(camera_, x, y, kSize, kSize, glm::dvec3(kCentre), kRadius + 1.0);
      if (tInner > 0.0) {
        worst = std::max(worst, std::abs(image->worldDepth(d) - t));
        ++hits;
      } else if (tOuter < 0.0) {
        EXPECT_EQ(d, 1.0f) << x << "," << y;
        EXPECT_EQ(image->color(x, y), glm::vec4(0.0f)) << x << "," << y;
        ++background;
      }
    }
  std::printf("depth: %d hit pixels, worst %.3f mm from the analytic sphere; %d background\n", hits, worst, background);
  EXPECT_GT(hits, 4000);
  EXPECT_GT(background, 4000);
  EXPECT_LT(worst, 0.25) << "mm (the tessellation is within 0.02 mm)";
}

TEST_F(GeometryRendererTest, TranslucentPartBlendsButKeepsTheOpaqueDepth) {
  // An opaque small sphere inside a translucent big one.
  source_->setMesh(meshOf({uvSphere(kCentre, 15.0f, glm::vec4(1, 0, 0, 1)),
                           uvSphere(kCentre, kRadius, glm::vec4(0, 0, 1, 0.4f))}));
  set("shading", "none");
  auto image = render();
  ASSERT_TRUE(image);
  const glm::vec4 centre = image->color(kSize / 2, kSize / 2);
  // Flat colours: 0.4 blue over opaque red (one translucent front face; its
  // back face is behind the red sphere and fails the depth test).
  EXPECT_NEAR(centre.r, 0.6, 0.01);
  EXPECT_NEAR(centre.b, 0.4, 0.01);
  EXPECT_NEAR(centre.a, 1.0, 0.01);
  const double t = sphereHit(camera_, kSize / 2, kSize / 2, kSize, kSize, glm::dvec3(kCentre), 15.0);
  EXPECT_NEAR(image->worldDepth(image->depth(kSize / 2, kSize / 2)), t, 0.25);
  // Outside the red sphere only the translucent one: front and back face blended, depth 1.
  const glm::ivec2 px = pixelOf(glm::normalize(glm::vec3(0.7f, 0.0f, 0.7f)));
  EXPECT_EQ(image->depth(px.x, px.y), 1.0f);
  EXPECT_NEAR(image->color(px.x, px.y).a, 1.0 - 0.6 * 0.6, 0.01);
}

TEST_F(GeometryRendererTest, MovingTheCameraUploadsNothing) {
  render();
  EXPECT_EQ(renderer_->uploadCount(), 1);
  camera_.eye = kCentre + glm::vec3(300.0f, 0.0f, 0.0f);
  set("camera", camera_);
  auto image = render();
  EXPECT_EQ(renderer_->uploadCount(), 1);
  ASSERT_TRUE(image);
  EXPECT_NEAR(image->color(kSize / 2, kSize / 2).a, 1.0, 1e-3);
}

}  // namespace
}  // namespace voxflow::test
