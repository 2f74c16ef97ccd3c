// The motion-edge pattern (paper §3, Fig. 1 left) ray-cast on the golf ball
// phantom, whose position at every step is known (phantoms/golf_ball.h):
// the edges of each step lie on the ball's silhouette at that step's
// position and carry that step's colour, older steps are thinner, masking
// leaves the current rendering alone, the one-node MotionEdges gives the
// same pixels as the hand-wired network, and only what a change concerns
// re-runs.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "volume/clipping_plane/clipping_plane.h"
#include "perception/motion_edges/motion_edges.h"
#include "volume/raycaster/raycaster.h"
#include "perception/tests/unit/test_motion_helpers.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "phantoms/golf_ball.h"

using namespace voxflow;
using namespace voxflow::motion_test;

namespace {

constexpr int kSize = 256;
constexpr int kPhantom = 128;

Camera golfCamera() {
  Camera c;
  c.eye = {0.0f, 0.0f, 270.0f};
  return c;
}

const nlohmann::json kGolfTf = nlohmann::json::array(
    {{{"pos", 0.0}, {"color", {0, 0, 0, 0}}}, {{"pos", 0.3}, {"color", {0.95, 0.95, 0.92, 0.0}}},
     {{"pos", 0.5}, {"color", {0.95, 0.95, 0.92, 0.9}}}, {{"pos", 1.0}, {"color", {1, 1, 1, 1}}}});

std::string rayCaster(Network& net, int offset) {
  const std::string id = "render_" + offsetId(offset);
  add<RayCaster>(net, id);
  set(net, id + ".mode", "iso");
  set(net, id + ".transfer_function", kGolfTf);
  set(net, id + ".camera", golfCamera());
  return id;
}

// Whether the eye ray through pixel position p (pixels, (0,0) top-left)
// hits the dimpled ball of step t: the analytic sphere first, then sphere
// tracing of the ball's signed distance inside it.
bool rayHitsBall(const GolfBallGeometry& g, const Camera& cam, glm::vec2 p, int t) {
  const glm::vec3 dir = cam.rayDirection(p / float(kSize), 1.0f);
  const glm::vec3 o = cam.eye / g.worldSize + 0.5f;  // model space (the cube centred at the origin)
  const glm::vec3 oc = o - g.centre(t);
  const float b = glm::dot(oc, dir), c = glm::dot(oc, oc) - g.radius * g.radius;
  const float disc = b * b - c;
  if (disc < 0.0f) return false;
  const float t1 = -b + std::sqrt(disc);
  for (float s = -b - std::sqrt(disc); s <= t1;) {
    const float d = g.signedDistance(o + s * dir, t);
    if (d < 1e-5f) return true;
    s += std::max(0.9f * d, 1e-5f);
  }
  return false;
}

// The ball's apparent radius in pixels at step t (its silhouette cone).
float apparentRadius(const GolfBallGeometry& g, const Camera& cam, int t) {
  const glm::vec3 world = (g.centre(t) - 0.5f) * g.worldSize;
  const float distance = glm::length(world - cam.eye);
  const float angle = std::asin(g.radius * g.worldSize / distance);
  return std::tan(angle) / std::tan(glm::radians(cam.fovY) * 0.5f) * (kSize / 2.0f);
}

// The hand-wired pattern (3 + 3, mask) on the 128^3 golf ball at 256^2,
// ray-cast as isosurfaces.
struct Rig {
  // Declared first, destroyed last: GL objects die while it is current.
  std::unique_ptr<gl::Context> context = gl::createHeadlessContext();
  gl::VolumeTextures textures;
  EvaluationContext ctx;
  EdgePattern pattern;
  std::unique_ptr<Network> net = std::make_unique<Network>();
  std::unique_ptr<Evaluator> evaluator;
  Canvas* canvas = nullptr;
  GolfBallGeometry ball;

  // The measuring tests need the full resolution; the others do with less.
  explicit Rig(int phantom = kPhantom, int size = kSize) {
    ctx.gl = context.get();
    ctx.volumeTextures = &textures;
    add<VolumeSource>(*net, "source");
    set(*net, "source.phantom_size", phantom);
    const std::string result = buildEdgePattern(*net, "source.sequence", pattern, rayCaster);
    add<MotionLegend>(*net, "legend");
    canvas = &add<Canvas>(*net, "canvas");
    canvas->setSize({size, size});
    net->connect(result + ".image", "legend.image");
    net->connect("legend.image", "canvas.image");
    evaluator = std::make_unique<Evaluator>(*net);
  }
  ~Rig() {
    evaluator.reset();
    net.reset();
    textures.clear();
  }
  const Image& image(const std::string& id) const {
    return *static_cast<ImageOutport*>(net->find(id)->outport("image"))->data();
  }
  void evaluate() {
    evaluator->evaluate(ctx);
    ASSERT_TRUE(canvas->image()) << canvas->status().toString() << " / " << net->find("render_0")->status().toString();
  }
};

// The measuring tests only read the images: they share one evaluated rig.
class GolfBallMotionEdges : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    rig_ = new Rig;
    rig_->evaluate();
  }
  static void TearDownTestSuite() {
    delete rig_;
    rig_ = nullptr;
  }
  void SetUp() override { ASSERT_TRUE(rig_->canvas->image()); }
  const Image& image(const std::string& id) const { return rig_->image(id); }
  static inline Rig* rig_ = nullptr;
  const EdgePattern& pattern_ = rig_->pattern;
  const GolfBallGeometry& ball_ = rig_->ball;
};

glm::vec3 straight(const glm::vec4& c) { return c.a > 0 ? glm::vec3(c) / c.a : glm::vec3(0); }

}  // namespace

TEST_F(GolfBallMotionEdges, EdgesOfEachStepLieOnItsSilhouetteAndCarryItsColour) {
  const Camera cam = golfCamera();
  for (int o : {-1, 1, -3}) {
    const int t = pattern_.current + o;
    const Image& edges = image("edges_" + offsetId(o));
    const glm::vec4 color = motion::offsetColor(o, 3, 3, pattern_.cold, pattern_.warm);
    const float thickness = motion::offsetThickness(o, pattern_.thickness, pattern_.falloff, false);
    auto inside = [&](glm::vec2 q) { return rayHitsBall(ball_, cam, q, t); };
    int core = 0, coreOff = 0, fringe = 0, fringeOff = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::vec4 px = edges.color(x, y);
        if (px.a <= 0.0f) continue;
        const glm::vec2 centre(x + 0.5f, y + 0.5f);
        if (px.a >= 0.999f) {
          ++core;
          if (!nearOutline(centre, 2.0f, inside)) {
            ++coreOff;
            EXPECT_TRUE(nearOutline(centre, 3.0f, inside)) << "offset " << o << " pixel " << x << "," << y;
          }
        } else {
          ++fringe;
          fringeOff += !nearOutline(centre, 2.0f + thickness / 2.0f, inside);
        }
        const glm::vec3 c = straight(px);
        ASSERT_NEAR(c.r, color.r, 1e-4f) << o;
        ASSERT_NEAR(c.g, color.g, 1e-4f) << o;
        ASSERT_NEAR(c.b, color.b, 1e-4f) << o;
      }
    const float circumference = 2.0f * 3.14159265f * apparentRadius(ball_, cam, t);
    std::cout << "offset " << o << ": " << core << " core pixels (" << coreOff << " off the silhouette by > 2 px), "
              << fringe << " fringe (" << fringeOff << " off by > 2 + thickness/2), circumference "
              << circumference << " px\n";
    EXPECT_GT(core, 0.8f * circumference * std::max(1.0f, thickness - 1.0f)) << o;  // a closed outline
    // The phantom is 128^3 (a voxel is 2 px here) and its dimples are ~3
    // voxels wide: where a pit sits on the rim, the voxelised ball's
    // silhouette may lie a little more than 2 px from the exact one.
    EXPECT_LE(coreOff, core / 200) << o;
    EXPECT_EQ(fringeOff, 0) << o;
  }
}

TEST_F(GolfBallMotionEdges, OlderStepsAreThinner) {
  auto width = [&](int o) {
    float area = 0;
    for (const auto& px : image("edges_" + offsetId(o)).colors()) area += px.a;
    return area / (2.0f * 3.14159265f * apparentRadius(ball_, golfCamera(), pattern_.current + o));
  };
  const float w1 = width(-1), w2 = width(-2), w3 = width(-3);
  std::cout << "mean edge width t-1 " << w1 << " px, t-2 " << w2 << " px, t-3 " << w3 << " px, t+3 " << width(3)
            << " px\n";
  EXPECT_GT(w1, w2 + 0.3f);
  EXPECT_GT(w2, w3 + 0.3f);
  EXPECT_NEAR(width(3), w1, 0.5f);  // no falloff for succeeding steps by default
}

TEST_F(GolfBallMotionEdges, MaskingLeavesEveryPixelOfTheCurrentRenderingUnchanged) {
  const Image& current = image("render_0");
  const Image& composed = image("compose");
  int covered = 0, edges = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (current.color(x, y).a > 0.01f) {  // the Compositor's default background test
        ++covered;
        ASSERT_EQ(composed.color(x, y), current.color(x, y)) << x << "," << y;
        ASSERT_EQ(composed.depth(x, y), current.depth(x, y)) << x << "," << y;
      } else {
        edges += composed.color(x, y).a > 0.0f;
      }
    }
  EXPECT_GT(covered, 3000);
  EXPECT_GT(edges, 1000);
}

TEST(GolfBallMotionEdgesNode, GivesTheSamePixelsAsTheHandWiredNetworkAndReRunsOnlyWhatChanged) {
  Rig rig(64, 128);
  Network* net_ = rig.net.get();
  const EdgePattern& pattern_ = rig.pattern;
  auto& motion = add<MotionEdges>(*net_, "motion");
  auto& canvas2 = add<Canvas>(*net_, "canvas2");
  canvas2.setSize(rig.canvas->size());
  net_->connect("source.sequence", "motion.sequence");
  net_->connect("motion.image", "canvas2.image");
  set(*net_, "motion.current", pattern_.current);
  set(*net_, "motion.mode", "iso");
  set(*net_, "motion.transfer_function", kGolfTf);
  set(*net_, "motion.camera", golfCamera());
  rig.evaluate();
  ASSERT_TRUE(canvas2.image()) << motion.status().toString();
  const Image& hand = rig.image("compose");
  const Image& node = *canvas2.image();
  ASSERT_EQ(node.size(), hand.size());
  EXPECT_EQ(node.colors(), hand.colors());
  EXPECT_EQ(node.depths(), hand.depths());
  EXPECT_EQ(node.depthRange(), hand.depthRange());

  // Inside it, a new edge colour re-runs the edges, not the ray casters...
  const Network& inner = *motion.internalNetwork();
  auto innerRuns = [&] {
    std::map<std::string, std::uint64_t> r;
    for (auto& p : inner.processors()) r[p->id()] = p->stats().runCount;
    return r;
  };
  auto before = innerRuns();
  set(*net_, "motion.cold_ramp", nlohmann::json::array({{{"pos", 0}, {"color", {0, 1, 0, 1}}}}));
  rig.evaluator->evaluate(rig.ctx);
  auto after = innerRuns();
  for (auto& [id, n] : after) {
    const bool reruns = id.starts_with("edges_m") || id.starts_with("stack_") || id == "compose" || id == "out-image";
    EXPECT_EQ(n, before[id] + (reruns ? 1 : 0)) << id;
  }
  // ... and a new current time re-renders every step, without rebuilding.
  before = after;
  set(*net_, "motion.current", 2);
  rig.evaluator->evaluate(rig.ctx);
  after = innerRuns();
  // (slice_0, the slice renderer of renderer=slice, is not wired: it never
  // runs. Step t-3 clamps to step 0 before and after: the same volume, so
  // its renderer and edges do not re-run.)
  auto stays = [](const std::string& id) {
    return id == "in-sequence" || id == "in-clip" || id == "in-geometry" || id == "slice_0" || id == "render_m3" ||
           id == "edges_m3";
  };
  for (auto& [id, n] : after) EXPECT_EQ(n, before[id] + (stays(id) ? 0 : 1)) << id;
  EXPECT_EQ(motion.buildCount(), 1);
  set(*net_, "motion.preceding", 1);
  rig.evaluator->evaluate(rig.ctx);
  EXPECT_EQ(motion.buildCount(), 2);
  EXPECT_EQ(motion.internalNetwork()->find("render_m2"), nullptr);
}

TEST(GolfBallMotionEdgesRuns, MovingTheCurrentTimeReRunsTheSelectorsAndDownstreamButALegendColourOnlyTheLegend) {
  Rig rig(64, 128);
  Network* net_ = rig.net.get();
  rig.evaluate();
  std::map<std::string, std::uint64_t> before;
  for (auto& p : net_->processors()) before[p->id()] = p->stats().runCount;
  set(*net_, "select_0.current", 4);
  rig.evaluator->evaluate(rig.ctx);
  // Step t+3 clamps to the last step before and after: its renderer and
  // edges see the same volume and do not re-run.
  for (auto& p : net_->processors()) {
    const bool stays = p->id() == "source" || p->id() == "render_p3" || p->id() == "edges_p3";
    EXPECT_EQ(p->stats().runCount, before[p->id()] + (stays ? 0 : 1)) << p->id();
  }
  for (auto& p : net_->processors()) before[p->id()] = p->stats().runCount;
  set(*net_, "legend.succeeding_color", "#00ffff");
  set(*net_, "legend.text_color", "#ffff00");
  const auto report = rig.evaluator->evaluate(rig.ctx);
  ASSERT_EQ(report.ran.size(), 2u);
  EXPECT_EQ(report.ran[0]->id(), "legend");
  EXPECT_EQ(report.ran[1]->id(), "canvas");
}

TEST(GolfBallMotionEdgesRuns, TheLegendSaysWhichStepAnOffsetPastTheEndShows) {
  Rig rig(32, 64);
  const auto& legend = static_cast<const MotionLegend&>(*rig.net->find("legend"));
  rig.evaluate();
  const int last = static_cast<int>(
      static_cast<VolumeSequenceOutport*>(rig.net->find("source")->outport("sequence"))->data()->size()) - 1;
  set(*rig.net, "select_0.current", last - 1);
  set(*rig.net, "legend.current", last - 1);
  rig.evaluate();
  const std::vector<std::string> clamped{"t\u22123", "t\u22122", "t\u22121", "t (rendered)", "t+1",
                                         "t+2: past the last step, shows step " + std::to_string(last),
                                         "t+3: past the last step, shows step " + std::to_string(last)};
  EXPECT_EQ(legend.lastLabels(), clamped);
  // Inside the series every label is plain.
  set(*rig.net, "select_0.current", 3);
  set(*rig.net, "legend.current", 3);
  rig.evaluate();
  EXPECT_EQ(legend.lastLabels()[5], "t+2");
  EXPECT_EQ(legend.lastLabels()[6], "t+3");
  // Cyclic data wraps: t+2 is then a real later step, and plain.
  for (auto& p : rig.net->processors())
    if (p->property("boundary")) set(*rig.net, p->id() + ".boundary", "wrap");
  set(*rig.net, "select_0.current", last - 1);
  set(*rig.net, "legend.current", last - 1);
  rig.evaluate();
  EXPECT_EQ(legend.lastLabels()[5], "t+2");
}

TEST(GolfBallMotionEdgesNode, ASharedClipPlaneCutsTheCurrentStepAndTheEdgesOfEveryStep) {
  // The plane x = 0 keeps x >= 0: the right half of the image (the camera
  // looks along -z through the plane). Without it, the pattern covers both
  // halves; with it, nothing is drawn left of the centre line but the half
  // of an edge line (at most 3 pixels wide) drawn along the cut itself.
  Rig rig(64, 128);
  Network& net = *rig.net;
  auto& motion = add<MotionEdges>(net, "motion");
  auto& canvas2 = add<Canvas>(net, "canvas2");
  canvas2.setSize({128, 128});
  net.connect("source.sequence", "motion.sequence");
  net.connect("motion.image", "canvas2.image");
  set(net, "motion.current", rig.pattern.current);
  set(net, "motion.mode", "iso");
  set(net, "motion.transfer_function", kGolfTf);
  set(net, "motion.camera", golfCamera());
  auto leftAndRight = [&] {
    rig.evaluator->evaluate(rig.ctx);
    EXPECT_TRUE(canvas2.image()) << motion.status().toString();
    std::pair<int, int> counts{0, 0};
    const Image& image = *canvas2.image();
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        if (image.color(x, y).a > 0.0f) (x < image.width() / 2 - 3 ? counts.first : counts.second) += 1;
    return counts;
  };
  const auto [leftBefore, rightBefore] = leftAndRight();
  ASSERT_GT(leftBefore, 200) << "the pattern must reach the left half, or the test proves nothing";
  ASSERT_GT(rightBefore, 200);

  add<ClippingPlane>(net, "plane");
  set(net, "plane.point", nlohmann::json::array({0, 0, 0}));
  set(net, "plane.normal", nlohmann::json::array({1, 0, 0}));
  net.connect("plane.plane", "motion.clip");
  const auto [left, right] = leftAndRight();
  EXPECT_EQ(left, 0) << "every step's renderer is clipped";
  EXPECT_GT(right, 200);
  // Edges of the other steps are there on the kept side (not only the current rendering).
  int edgePixels = 0;
  const Image& image = *canvas2.image();
  const Network& inner = *motion.internalNetwork();
  const Image& current = *static_cast<const ImageOutport*>(inner.find("render_0")->outport("image"))->data();
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      edgePixels += image.color(x, y).a > 0.0f && current.color(x, y).a == 0.0f;
  EXPECT_GT(edgePixels, 50);
}
