// The depth-coded cross-hair on the ray-cast vessel phantom, whose vessel
// depths are known (phantoms/vessels.h): relative mapping gives three
// distinct bands in depth order on the three vessels of the probe row,
// absolute mapping keeps the order, every pixel off the cross-hair is the
// renderer's, and a hundred cursor moves never re-run the renderer.
#include <cstring>

#include <gtest/gtest.h>

#include "base/canvas/canvas.h"
#include "perception/depth_crosshair/depth_crosshair.h"
#include "volume/raycaster/raycaster.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/event.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/graph/network.h"
#include "phantoms/vessels.h"
#include "volume/volume_source/volume_source.h"

using namespace voxflow;

namespace {

constexpr int kSize = 192;

// Normalised image position of a world point seen by `camera`.
glm::vec2 project(const Camera& camera, glm::vec3 world, float aspect = 1.0f) {
  const glm::vec4 clip = camera.projection(aspect) * camera.view() * glm::vec4(world, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {(ndc.x + 1.0f) * 0.5f, (1.0f - ndc.y) * 0.5f};
}

class DepthCrosshairVessels : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = gl::createHeadlessContext();
    ctx_.gl = context_.get();
    ctx_.volumeTextures = &textures_;
    auto& src = net_.add(std::make_unique<VolumeSource>(), "source");
    ASSERT_FALSE(src.property("phantom")->fromJson("vessels"));
    ASSERT_FALSE(src.property("phantom_size")->fromJson(96));
    rc_ = &net_.add(std::make_unique<RayCaster>(), "raycaster");
    ASSERT_FALSE(rc_->property("mode")->fromJson("mip"));
    cross_ = &net_.add(std::make_unique<DepthCrosshair>(), "crosshair");
    canvas_ = static_cast<Canvas*>(&net_.add(std::make_unique<Canvas>(), "canvas"));
    canvas_->setSize({kSize, kSize});
    net_.connect("source.volume", "raycaster.volume");
    net_.connect("raycaster.image", "crosshair.image");
    net_.connect("crosshair.image", "canvas.image");

    // The probe row: model y = 0.70 crosses the left (nearest), middle and
    // right (farthest) vessels. Their centres in the image:
    const VesselGeometry g;
    const float world = g.worldSize;
    for (const auto& p : g.depthProbes()) {
      const glm::vec3 w = (glm::vec3(p.frontXY, p.z) - 0.5f) * world;
      probes_.push_back(project(Camera{}, w));
      probeDistance_.push_back(glm::length(Camera{}.eye - w) - p.radius * world);  // front surface
    }
    // The cursor: on the middle vessel's row, the vertical line far right,
    // outside the volume (it sees only background).
    cursor_ = {0.85f, probes_[1].y};
    ASSERT_FALSE(cross_->property("position")->fromJson({cursor_.x, cursor_.y}));
    ASSERT_FALSE(cross_->property("thickness")->fromJson(1));
  }
  const Image& evaluate() {
    evaluator_.evaluate(ctx_);
    EXPECT_TRUE(rc_->status().isReady()) << rc_->status().toString();
    return *canvas_->image();
  }
  const Image& rendered() const { return *static_cast<const ImageOutport*>(rc_->outport("image"))->data(); }
  const CrosshairDepths& depths() const {
    return *static_cast<const CrosshairDepthsOutport*>(cross_->outport("depths"))->data();
  }
  glm::ivec2 pixel(glm::vec2 p) const {
    return {DepthCrosshair::pixelOf(p.x, kSize), DepthCrosshair::pixelOf(p.y, kSize)};
  }
  // The colour at a vessel's centre on the cursor row (its nearest point).
  glm::vec4 colourAt(const Image& img, int probe) const {
    const glm::ivec2 c = pixel({probes_[probe].x, cursor_.y});
    return img.color(c.x, c.y);
  }

  // Destroyed in reverse: the network's GL objects, then the textures, then
  // the context they belong to.
  std::unique_ptr<gl::Context> context_;
  gl::VolumeTextures textures_;
  EvaluationContext ctx_;
  Network net_;
  Evaluator evaluator_{net_};
  Processor* rc_ = nullptr;
  Processor* cross_ = nullptr;
  Canvas* canvas_ = nullptr;
  std::vector<glm::vec2> probes_;
  std::vector<float> probeDistance_;
  glm::vec2 cursor_{0.0f};
};

}  // namespace

TEST_F(DepthCrosshairVessels, TheRenderedDepthsAreTheVesselsKnownDepths) {
  ASSERT_EQ(probes_.size(), 3u);
  evaluate();
  const Image& img = rendered();
  for (int i = 0; i < 3; ++i) {
    const glm::ivec2 c = pixel({probes_[i].x, cursor_.y});
    const float d = img.depth(c.x, c.y);
    ASSERT_LT(d, 1.0f) << "vessel " << i << " not hit at " << c.x << "," << c.y;
    // MIP depth = where the maximum is first reached: about a voxel (1.25 mm)
    // inside the front surface.
    EXPECT_NEAR(img.worldDepth(d), probeDistance_[i], 3.0f) << "vessel " << i;
    RecordProperty("vessel" + std::to_string(i) + "_mm",
                   std::to_string(img.worldDepth(d)) + " (surface " + std::to_string(probeDistance_[i]) + ")");
  }
}

TEST_F(DepthCrosshairVessels, RelativeMappingGivesThreeDistinctBandsInDepthOrderNearestBrightRed) {
  const Image& out = evaluate();
  const auto& d = depths();
  ASSERT_EQ(d.bands.size(), 3u) << "the cursor row should cross exactly the three vessels";
  for (int i = 0; i < 3; ++i) {
    // Band i is vessel i (left = nearest), at the vessel's known distance.
    EXPECT_NEAR(d.bands[i].nearestMm, probeDistance_[i], 3.0f) << "band " << i;
  }
  const glm::vec4 nearC = colourAt(out, 0), midC = colourAt(out, 1), farC = colourAt(out, 2);
  // Red -> black: the nearest vessel at the start (bright red); vessel i's
  // nearest point at i / 2.5 (three intervals, spread 0.5).
  EXPECT_GT(nearC.r, 0.9f);
  EXPECT_NEAR(midC.r, 0.6f, 0.1f);
  EXPECT_NEAR(farC.r, 0.2f, 0.1f);
  EXPECT_GT(nearC.r - midC.r, 0.2f);
  EXPECT_GT(midC.r - farC.r, 0.2f);
  for (auto c : {nearC, midC, farC}) EXPECT_EQ(glm::vec3(c.g, c.b, 1.0f - c.a), glm::vec3(0.0f));
  RecordProperty("relative_red", std::to_string(nearC.r) + " " + std::to_string(midC.r) + " " + std::to_string(farC.r));

  // Absolute: still in order, but closer shades (the vessels span only
  // part of the depth range).
  ASSERT_FALSE(cross_->property("mapping")->fromJson("absolute"));
  const Image& abs = evaluate();
  const glm::vec4 a0 = colourAt(abs, 0), a1 = colourAt(abs, 1), a2 = colourAt(abs, 2);
  EXPECT_GT(a0.r, a1.r);
  EXPECT_GT(a1.r, a2.r);
  EXPECT_LT(a0.r - a2.r, nearC.r - farC.r);
  RecordProperty("absolute_red", std::to_string(a0.r) + " " + std::to_string(a1.r) + " " + std::to_string(a2.r));
  // Absolute colour = 1 - depth on red -> black.
  const glm::ivec2 c0 = pixel({probes_[0].x, cursor_.y});
  EXPECT_NEAR(a0.r, 1.0f - rendered().depth(c0.x, c0.y), 1e-6f);
}

TEST_F(DepthCrosshairVessels, EveryPixelOffTheCrossHairIsTheRenderersByteForByte) {
  ASSERT_FALSE(cross_->property("thickness")->fromJson(3));
  const Image& out = evaluate();
  const Image& in = rendered();
  ASSERT_EQ(out.size(), in.size());
  const glm::ivec2 c = pixel(cursor_);
  int differ = 0, onLines = 0, onLinesChanged = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const bool on = std::abs(y - c.y) <= 1 || std::abs(x - c.x) <= 1;
      const bool same = std::memcmp(&out.color(x, y), &in.color(x, y), sizeof(glm::vec4)) == 0;
      if (on) {
        ++onLines;
        onLinesChanged += !same;
      } else {
        differ += !same;
      }
    }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(onLines, 3 * kSize * 2 - 9);
  EXPECT_EQ(onLinesChanged, onLines);  // vessels recoloured, background marked grey
  EXPECT_EQ(std::memcmp(out.depths().data(), in.depths().data(), in.depths().size() * sizeof(float)), 0);
}

TEST_F(DepthCrosshairVessels, AHundredCursorMovesNeverReRunTheRayCaster) {
  evaluate();
  ASSERT_EQ(rc_->stats().runCount, 1u);
  const auto sourceRuns = net_.find("source")->stats().runCount;
  for (int i = 0; i < 100; ++i) {
    MouseEvent move(MouseEvent::Action::Move, {float(20 + i), float(40 + (i * 13) % 100)}, {kSize, kSize});
    canvas_->propagateEvent(move);
    ASSERT_TRUE(move.isHandled());
    const auto report = evaluator_.evaluate(ctx_);
    ASSERT_EQ(report.ran, (std::vector<Processor*>{cross_, canvas_})) << "move " << i;
  }
  EXPECT_EQ(rc_->stats().runCount, 1u);
  EXPECT_EQ(net_.find("source")->stats().runCount, sourceRuns);
  EXPECT_EQ(cross_->stats().runCount, 101u);
  EXPECT_EQ(canvas_->stats().runCount, 101u);
  // A drag still reaches the renderer's camera (and re-runs it).
  MouseEvent press(MouseEvent::Action::Press, {90, 90}, {kSize, kSize}, MouseButton::Left);
  MouseEvent drag(MouseEvent::Action::Move, {110, 90}, {kSize, kSize}, MouseButton::Left);
  canvas_->propagateEvent(press);
  canvas_->propagateEvent(drag);
  evaluate();
  EXPECT_EQ(rc_->stats().runCount, 2u);
}
