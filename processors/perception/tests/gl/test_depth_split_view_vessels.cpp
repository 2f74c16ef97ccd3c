// The split view on the ray-cast vessel phantom: the side view shows only
// what lies behind the cutting plane, a vessel crossing the plane shows red
// where it crosses, and a vessel wholly in front of the plane does not
// appear at all (the side view is the same, bit for bit, without it).
#include <cstring>

#include <gtest/gtest.h>

#include "base/canvas/canvas.h"
#include "volume/raycaster/raycaster.h"
#include "perception/split_view/split_view.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/event.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/graph/network.h"
#include "phantoms/vessels.h"
#include "voxflow/ports/volume_port.h"

using namespace voxflow;

namespace {

constexpr int kView = 160;  // each half
constexpr int kPhantom = 96;
constexpr int kFrontCrossing = 7;  // (0.30,0.58,0.76) -> (0.88,0.60,0.88), crosses the plane
constexpr int kRight = 6;          // (0.70,0.45,0.24) -> (0.70,0.96,0.24), wholly in front of it

// Emits a given volume (so a test can take a vessel out of the tree).
class GivenVolume : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"TestGivenVolume", "Given Volume", "Test", "Emits a volume."};
  GivenVolume() : Processor(processorInfo) { addPort(out); }
  VolumeOutport out{"volume"};
  std::shared_ptr<const Volume> volume;
  void setVolume(std::shared_ptr<const Volume> v) {
    volume = std::move(v);
    invalidate();
  }

 protected:
  void process(EvaluationContext&) override { out.setData(volume); }
};

std::shared_ptr<const Volume> vessels(std::vector<int> without = {}) {
  VesselGeometry g;
  std::sort(without.rbegin(), without.rend());
  for (int i : without) g.segments.erase(g.segments.begin() + i);
  return makeVessels(kPhantom, g).step(0);
}

glm::vec2 project(const Camera& camera, glm::vec3 world, float aspect = 1.0f) {
  const glm::vec4 clip = camera.projection(aspect) * camera.view() * glm::vec4(world, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {(ndc.x + 1.0f) * 0.5f, (1.0f - ndc.y) * 0.5f};
}

bool isRed(glm::vec4 c) { return c.a > 0.9f && c.r > 0.6f && c.g < 0.25f && c.b < 0.25f; }

class SplitViewVessels : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = gl::createHeadlessContext();
    ctx_.gl = context_.get();
    ctx_.volumeTextures = &textures_;
    source_ = static_cast<GivenVolume*>(&net_.add(std::make_unique<GivenVolume>(), "source"));
    source_->setVolume(vessels());
    front_ = &net_.add(std::make_unique<RayCaster>(), "front");
    split_ = static_cast<SplitView*>(&net_.add(std::make_unique<SplitView>(), "split"));
    side_ = split_->inner().find("side");  // the split view's own side renderer
    canvas_ = static_cast<Canvas*>(&net_.add(std::make_unique<Canvas>(), "canvas"));
    canvas_->setSize({2 * kView, kView});
    for (auto* p : {front_, static_cast<Processor*>(split_)}) ASSERT_FALSE(p->property("mode")->fromJson("mip"));
    net_.connect("source.volume", "front.volume");
    net_.connect("source.volume", "split.volume");
    net_.connect("front.image", "split.front");
    net_.connect("split.image", "canvas.image");
    net_.addLink({{"front", "camera"}, {"split", "camera"}, true});
    // The cut: the vertical line through model x = 0.6 at mid depth; the
    // cursor low, so the horizontal line stays off what is measured.
    const glm::vec3 w = (glm::vec3(0.6f, 0.5f, 0.5f) - 0.5f) * 120.0f;
    split_->setCursor({project(Camera{}, w).x, 0.97f});
  }
  const Image& evaluate() {
    evaluator_.evaluate(ctx_);
    EXPECT_TRUE(side_->status().isReady()) << side_->status().toString();
    return *canvas_->image();
  }
  const Image& sideImage() const { return *static_cast<const ImageOutport*>(side_->outport("image"))->data(); }
  glm::vec4 plane() const { return static_cast<const Vec4Property*>(split_->property("side_clip_plane"))->get(); }
  Camera sideCamera() const { return static_cast<const CameraProperty*>(side_->property("camera"))->get(); }
  static glm::vec3 world(glm::vec3 model) { return (model - 0.5f) * 120.0f; }

  // Red pixels of the side view within `radius` pixels of a normalised point.
  int redNear(const Image& side, glm::vec2 at, int radius) const {
    const glm::ivec2 c(at * glm::vec2(side.size()));
    int n = 0;
    for (int y = c.y - radius; y <= c.y + radius; ++y)
      for (int x = c.x - radius; x <= c.x + radius; ++x)
        if (x >= 0 && y >= 0 && x < side.width() && y < side.height() && isRed(side.color(x, y))) ++n;
    return n;
  }

  std::unique_ptr<gl::Context> context_;
  gl::VolumeTextures textures_;
  EvaluationContext ctx_;
  Network net_;
  Evaluator evaluator_{net_};
  GivenVolume* source_ = nullptr;
  Processor* front_ = nullptr;
  Processor* side_ = nullptr;
  SplitView* split_ = nullptr;
  Canvas* canvas_ = nullptr;
};

}  // namespace

TEST_F(SplitViewVessels, AVesselCrossingThePlaneShowsRedInTheSideViewWhereItCrosses) {
  const Image out = evaluate();  // a copy: the canvas's image is replaced below
  ASSERT_EQ(out.size(), glm::ivec2(2 * kView, kView));
  // Where the front crossing's centre line meets the plane, in the side view.
  const glm::vec4 p = plane();
  const VesselSegment seg = defaultVesselTree()[kFrontCrossing];
  const glm::vec3 a = world(seg.start), b = world(seg.end);
  const float t = (p.w - glm::dot(glm::vec3(p), a)) / glm::dot(glm::vec3(p), b - a);
  ASSERT_GT(t, 0.0f);
  ASSERT_LT(t, 1.0f);
  const glm::vec2 at = project(sideCamera(), a + t * (b - a));
  const int red = redNear(sideImage(), at, 3);
  EXPECT_GE(red, 4) << "at " << at.x << "," << at.y;
  RecordProperty("red_pixels_at_crossing", red);
  // The same in the split view's right half.
  int redOut = 0;
  const glm::ivec2 c(at * glm::vec2(kView));
  for (int y = c.y - 3; y <= c.y + 3; ++y)
    for (int x = c.x - 3; x <= c.x + 3; ++x) redOut += isRed(out.color(kView + x, y));
  EXPECT_EQ(redOut, red);
  // Without that vessel the red there is gone.
  source_->setVolume(vessels({kFrontCrossing}));
  evaluate();
  EXPECT_EQ(redNear(sideImage(), at, 3), 0);
  // And the front view never shows the highlight.
  int frontRed = 0;
  for (int y = 0; y < kView; ++y)
    for (int x = 0; x < kView - 2; ++x) frontRed += isRed(out.color(x, y));
  EXPECT_EQ(frontRed, 0);
}

TEST_F(SplitViewVessels, AVesselWhollyInFrontOfThePlaneDoesNotAppearInTheSideView) {
  // The right vessel lies beyond the plane on the cut-away side everywhere.
  const glm::vec4 p = plane();
  const VesselSegment seg = defaultVesselTree()[kRight];
  for (float t : {0.0f, 0.5f, 1.0f}) {
    const glm::vec3 c = world(seg.start + t * (seg.end - seg.start));
    ASSERT_LT(glm::dot(glm::vec3(p), c) - p.w, -seg.radius * 120.0f - 1.0f);
  }
  evaluate();
  const Image with = sideImage();
  source_->setVolume(vessels({kRight}));
  evaluate();
  const Image& without = sideImage();
  // Not a pixel differs: colour and depth.
  EXPECT_EQ(std::memcmp(with.colors().data(), without.colors().data(), with.colors().size() * sizeof(glm::vec4)), 0);
  EXPECT_EQ(std::memcmp(with.depths().data(), without.depths().data(), with.depths().size() * sizeof(float)), 0);
  // Without the cut it would be seen: the side views differ.
  ASSERT_FALSE(side_->property("clip_enabled")->fromJson(false));
  evaluate();
  const Image unclippedWithout = sideImage();
  source_->setVolume(vessels());
  evaluate();
  EXPECT_NE(std::memcmp(unclippedWithout.colors().data(), sideImage().colors().data(),
                        unclippedWithout.colors().size() * sizeof(glm::vec4)),
            0);
}

TEST_F(SplitViewVessels, MovingTheCursorReRunsTheSideViewOnlyAndMovesTheCut) {
  evaluate();
  const auto frontRuns = front_->stats().runCount;
  const Image before = sideImage();
  for (int i = 0; i < 10; ++i) {
    MouseEvent move(MouseEvent::Action::Move, {float(40 + 8 * i), 60.0f}, {2 * kView, kView});
    canvas_->propagateEvent(move);
    ASSERT_TRUE(move.isHandled());
    evaluate();
  }
  EXPECT_EQ(front_->stats().runCount, frontRuns);
  EXPECT_EQ(side_->stats().runCount, 11u);
  EXPECT_NE(std::memcmp(before.colors().data(), sideImage().colors().data(), before.colors().size() * sizeof(glm::vec4)),
            0);
  // Turning the front camera turns the side camera with it.
  MouseEvent press(MouseEvent::Action::Press, {80, 80}, {2 * kView, kView}, MouseButton::Left);
  MouseEvent drag(MouseEvent::Action::Move, {100, 80}, {2 * kView, kView}, MouseButton::Left);
  canvas_->propagateEvent(press);
  canvas_->propagateEvent(drag);
  evaluate();
  EXPECT_EQ(front_->stats().runCount, frontRuns + 1);
  const Camera front = static_cast<const CameraProperty*>(front_->property("camera"))->get();
  EXPECT_EQ(sideCamera(), SplitView::sideCamera(front));
}
