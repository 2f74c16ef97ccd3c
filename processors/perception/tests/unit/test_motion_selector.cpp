// TimeStepSelector (clamp/wrap, linked current time) and the motion-edge
// pattern built from atomic processors on CPU slices of the golf ball:
// where the edges of each step are, their colours and thicknesses, what
// masking leaves alone, and what re-runs when the current time or a legend
// colour changes.
#include <gtest/gtest.h>

#include <cmath>

#include "volume/slice_renderer/slice_renderer.h"
#include "perception/tests/unit/test_motion_helpers.h"
#include "voxflow/graph/evaluator.h"
#include "phantoms/golf_ball.h"

using namespace voxflow;
using namespace voxflow::motion_test;

TEST(TimeStepSelector, ClampAndWrap) {
  EXPECT_EQ(TimeStepSelector::resolveStep(3, -1, 7, false), 2);
  EXPECT_EQ(TimeStepSelector::resolveStep(3, 3, 7, false), 6);
  EXPECT_EQ(TimeStepSelector::resolveStep(1, -3, 7, false), 0);
  EXPECT_EQ(TimeStepSelector::resolveStep(5, 3, 7, false), 6);
  EXPECT_EQ(TimeStepSelector::resolveStep(1, -3, 7, true), 5);
  EXPECT_EQ(TimeStepSelector::resolveStep(5, 3, 7, true), 1);
  EXPECT_EQ(TimeStepSelector::resolveStep(0, -15, 7, true), 6);
  EXPECT_EQ(TimeStepSelector::resolveStep(100, 0, 7, false), 6);
  EXPECT_EQ(TimeStepSelector::resolveStep(100, 0, 7, true), 100 % 7);
  EXPECT_EQ(TimeStepSelector::resolveStep(0, 0, 0, false), -1);
}

namespace {

struct Selectors {
  Network net;
  VolumeSource& source = add<VolumeSource>(net, "source");
  TimeStepSelector& before = add<TimeStepSelector>(net, "before");
  TimeStepSelector& now = add<TimeStepSelector>(net, "now");
  TimeStepSelector& after = add<TimeStepSelector>(net, "after");
  SliceRenderer& slice = add<SliceRenderer>(net, "slice");
  Canvas& canvas = add<Canvas>(net, "canvas");
  Evaluator evaluator{net};
  EvaluationContext ctx;
  Selectors() {
    set(net, "source.phantom_size", 16);
    for (auto* s : {"before", "now", "after"}) net.connect("source.sequence", std::string(s) + ".sequence");
    set(net, "before.offset", -1);
    set(net, "after.offset", 1);
    net.addLink({{"now", "current"}, {"before", "current"}, true});
    net.addLink({{"now", "current"}, {"after", "current"}, true});
    // Only `now` is rendered, but the selectors all need a sink downstream to run:
    net.connect("now.volume", "slice.volume");
    net.connect("slice.image", "canvas.image");
    canvas.setSize({16, 16});
  }
};

}  // namespace

TEST(TimeStepSelector, OutputsTheStepItselfAndFollowsTheLinkedCurrentTime) {
  Selectors s;
  set(s.net, "now.current", 2);
  EXPECT_EQ(s.before.property("current")->toJson(), 2);
  EXPECT_EQ(s.after.property("current")->toJson(), 2);
  s.evaluator.evaluate(s.ctx);
  auto* sequenceOut = static_cast<VolumeSequenceOutport*>(s.source.outport("sequence"));
  auto* volumeOut = static_cast<VolumeOutport*>(s.now.outport("volume"));
  EXPECT_EQ(volumeOut->data(), sequenceOut->data()->step(2));  // shared, not copied
  EXPECT_EQ(s.now.selectedStep(), 2);
  // Moving any selector's current moves the others (bidirectional links).
  set(s.net, "after.current", 4);
  EXPECT_EQ(s.now.property("current")->toJson(), 4);
  EXPECT_EQ(s.before.property("current")->toJson(), 4);
}

TEST(TimeStepSelector, BoundaryAtTheEnds) {
  // The golf ball has 7 steps: at 6, +1 clamps to 6 or wraps to 0.
  Network net;
  auto& source = add<VolumeSource>(net, "source");
  auto& sel = add<TimeStepSelector>(net, "sel");
  auto& slice = add<SliceRenderer>(net, "slice");
  auto& canvas = add<Canvas>(net, "canvas");
  (void)slice;
  set(net, "source.phantom_size", 16);
  net.connect("source.sequence", "sel.sequence");
  net.connect("sel.volume", "slice.volume");
  net.connect("slice.image", "canvas.image");
  canvas.setSize({8, 8});
  set(net, "sel.current", 6);
  set(net, "sel.offset", 1);
  Evaluator ev(net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  EXPECT_EQ(sel.selectedStep(), 6);
  set(net, "sel.boundary", "wrap");
  ev.evaluate(ctx);
  EXPECT_EQ(sel.selectedStep(), 0);
  set(net, "sel.offset", -8);
  ev.evaluate(ctx);
  EXPECT_EQ(sel.selectedStep(), 5);
  EXPECT_EQ(source.loadCount(), 1);  // the sequence is made once
}

TEST(TimeStepSelector, ACurrentStepTheSeriesDoesNotHaveIsAnErrorNotAWrappedStep) {
  // A legend names `current`: 99 on a 7-step series must not render step 1
  // under a legend saying 99, whatever the boundary of the neighbours.
  Selectors s;
  for (const char* boundary : {"clamp", "wrap"}) {
    set(s.net, "now.boundary", boundary);
    set(s.net, "now.current", 99);
    s.evaluator.evaluate(s.ctx);
    EXPECT_FALSE(s.now.status().isReady()) << boundary;
    EXPECT_NE(s.now.status().toString().find("current step 99 is not a step of this series (0..6)"),
              std::string::npos)
        << s.now.status().toString();
    EXPECT_EQ(s.canvas.image(), nullptr) << boundary;
  }
  set(s.net, "now.current", 6);
  s.evaluator.evaluate(s.ctx);
  EXPECT_TRUE(s.now.status().isReady()) << s.now.status().toString();
  EXPECT_EQ(s.now.selectedStep(), 6);
  EXPECT_NE(s.canvas.image(), nullptr);
}

// --- the motion-edge pattern on slices ---------------------------------------

namespace {

constexpr int kPhantom = 128;
constexpr int kImage = 256;

// Axial slices through the ball's centre plane (z = 0.5).
std::string sliceRenderer(Network& net, int offset) {
  const std::string id = "render_" + offsetId(offset);
  add<SliceRenderer>(net, id);
  set(net, id + ".position", 0.5);
  // Inside the ball opaque white-ish: intensity 200 of 200 -> 1.
  set(net, id + ".transfer_function",
      nlohmann::json::array({{{"pos", 0.0}, {"color", {0, 0, 0, 0}}}, {{"pos", 0.45}, {"color", {0, 0, 0, 0}}},
                             {{"pos", 0.55}, {"color", {0.9, 0.85, 0.8, 1}}}, {{"pos", 1.0}, {"color", {1, 1, 1, 1}}}}));
  return id;
}

struct SlicePattern {
  Network net;
  VolumeSource& source = add<VolumeSource>(net, "source");
  Canvas* canvas = nullptr;
  MotionLegend* legend = nullptr;
  Evaluator evaluator{net};
  EvaluationContext ctx;
  GolfBallGeometry ball;
  float sliceZ = (kPhantom / 2 + 0.5f) / kPhantom;  // position 0.5 picks slice 64
  explicit SlicePattern(const EdgePattern& p = {}) {
    set(net, "source.phantom_size", kPhantom);
    const std::string result = buildEdgePattern(net, "source.sequence", p, sliceRenderer);
    legend = &add<MotionLegend>(net, "legend");
    canvas = &add<Canvas>(net, "canvas");
    net.connect(result + ".image", "legend.image");
    net.connect("legend.image", "canvas.image");
    canvas->setSize({kImage, kImage});
  }
  const Image& image(const std::string& id) {
    return *static_cast<ImageOutport*>(net.find(id)->outport("image"))->data();
  }
  // Pixel distance of a pixel centre from the ball's cross-section at step t.
  float distanceFromBall(int x, int y, int t) const {
    const glm::vec3 c = ball.centre(t);
    const glm::vec2 centre(c.x * kImage, (1.0f - c.y) * kImage);
    return glm::length(glm::vec2(x + 0.5f, y + 0.5f) - centre) - ball.radius * kImage;
  }
};

glm::vec3 straight(const glm::vec4& c) { return c.a > 0 ? glm::vec3(c) / c.a : glm::vec3(0); }

}  // namespace

TEST(MotionEdgesOnSlices, EdgesOfEachStepLieOnItsKnownOutlineInItsColour) {
  EdgePattern p;
  SlicePattern s(p);
  s.evaluator.evaluate(s.ctx);
  ASSERT_TRUE(s.canvas->image()) << s.canvas->status().toString();
  // The dimples pit the outline by up to dimpleDepth * radius.
  const float pit = s.ball.dimpleDepth * s.ball.radius * kImage;
  for (int o : {-3, -2, -1, 1, 2, 3}) {
    const int t = p.current + o;
    const Image& edges = s.image("edges_" + offsetId(o));
    const glm::vec4 color = motion::offsetColor(o, 3, 3, p.cold, p.warm);
    const float thickness = motion::offsetThickness(o, p.thickness, p.falloff, p.falloffSucceeding);
    auto inside = [&](glm::vec2 q) {
      return s.ball.signedDistance({q.x / kImage, 1.0f - q.y / kImage, s.sliceZ}, t) < 0.0f;
    };
    int n = 0, core = 0, coreFar = 0;
    for (int y = 0; y < kImage; ++y)
      for (int x = 0; x < kImage; ++x) {
        const glm::vec4 px = edges.color(x, y);
        if (px.a <= 0.0f) continue;
        ++n;
        const glm::vec2 centre(x + 0.5f, y + 0.5f);
        // Near the undimpled circle of step t: outside by at most 2 px,
        // inside by at most the dimples' depth more.
        const float d = s.distanceFromBall(x, y, t);
        EXPECT_LE(d, 2.0f) << "offset " << o << " pixel " << x << "," << y;
        EXPECT_GE(d, -pit - thickness) << "offset " << o << " pixel " << x << "," << y;
        // The drawn line's core (full coverage) within 2 px of the actual,
        // dimpled outline of the slice at step t; its anti-aliased fringe
        // within half the thickness more.
        if (px.a >= 0.999f) {
          ++core;
          if (!nearOutline(centre, 2.0f, inside)) {
            ++coreFar;
            EXPECT_TRUE(nearOutline(centre, 3.0f, inside)) << "offset " << o << " pixel " << x << "," << y;
          }
        } else {
          EXPECT_TRUE(nearOutline(centre, 2.0f + thickness / 2.0f, inside)) << "offset " << o << " pixel " << x << "," << y;
        }
        // The colour of step t (straight: the fringe is the same colour, less alpha).
        const glm::vec3 c = straight(px);
        EXPECT_NEAR(c.r, color.r, 1e-4f);
        EXPECT_NEAR(c.g, color.g, 1e-4f);
        EXPECT_NEAR(c.b, color.b, 1e-4f);
      }
    EXPECT_GT(core, 2.0f * s.ball.radius * kImage * 3.0f) << "offset " << o;  // a closed outline
    // The volume samples the dimples (pits ~3 voxels wide) at 128^3 and the
    // image has 2 pixels per voxel: a pixel or two of a pit's rim may be
    // reconstructed a pixel off the exact outline.
    EXPECT_LE(coreFar, core / 200) << "offset " << o;
    EXPECT_GT(n, core);
  }
}

TEST(MotionEdgesOnSlices, OlderStepsAreThinner) {
  SlicePattern s;
  s.evaluator.evaluate(s.ctx);
  const float circumference = 2.0f * 3.14159265f * s.ball.radius * kImage;
  auto width = [&](int o) {
    float area = 0;
    for (const auto& px : s.image("edges_" + offsetId(o)).colors()) area += px.a;
    return area / circumference;
  };
  const float w1 = width(-1), w2 = width(-2), w3 = width(-3);
  EXPECT_GT(w1, w2 + 0.3f);
  EXPECT_GT(w2, w3 + 0.3f);
  EXPECT_NEAR(w1, 3.0f, 0.8f);
  EXPECT_NEAR(w3, 3.0f * 0.49f, 0.6f);
  // Succeeding steps keep the full thickness (falloff applies to older steps).
  EXPECT_NEAR(width(3), w1, 0.4f);
}

TEST(MotionEdgesOnSlices, MaskingLeavesTheCurrentRenderingUnchanged) {
  SlicePattern s;
  s.evaluator.evaluate(s.ctx);
  const Image& current = s.image("render_0");
  const Image& composed = s.image("compose");
  int covered = 0, edgesShown = 0;
  for (int y = 0; y < kImage; ++y)
    for (int x = 0; x < kImage; ++x) {
      if (current.color(x, y) != glm::vec4(0.0f)) {
        ++covered;
        ASSERT_EQ(composed.color(x, y), current.color(x, y)) << x << "," << y;
        ASSERT_EQ(composed.depth(x, y), current.depth(x, y));
      } else {
        edgesShown += composed.color(x, y).a > 0.0f;
      }
    }
  EXPECT_GT(covered, 3000);
  EXPECT_GT(edgesShown, 1000);
  // With blending, the edges of t-1 and t+1 also show inside the current disc.
  EdgePattern blend;
  blend.mask = false;
  SlicePattern b(blend);
  b.evaluator.evaluate(b.ctx);
  int changed = 0;
  const Image& cur = b.image("render_0");
  const Image& out = b.image("compose");
  for (int y = 0; y < kImage; ++y)
    for (int x = 0; x < kImage; ++x)
      changed += cur.color(x, y) != glm::vec4(0.0f) && out.color(x, y) != cur.color(x, y);
  EXPECT_GT(changed, 200);
}

TEST(MotionEdgesOnSlices, MovingTheCurrentTimeReRunsTheSelectorsAndEverythingDownstream) {
  SlicePattern s;
  s.evaluator.evaluate(s.ctx);
  auto runs = [&](const std::string& id) { return s.net.find(id)->stats().runCount; };
  std::map<std::string, std::uint64_t> before;
  for (auto& p : s.net.processors()) before[p->id()] = p->stats().runCount;
  set(s.net, "select_m3.current", 4);  // any selector: the link moves them all
  const auto report = s.evaluator.evaluate(s.ctx);
  // Step t+3 clamps to the last step (6) before and after the move: the
  // same volume, so its renderer and edge detector do not re-run.
  auto unchangedStep = [](const std::string& id) { return id == "render_p3" || id == "edges_p3"; };
  for (auto& p : s.net.processors()) {
    const bool shouldRun = p->id() != "source" && !unchangedStep(p->id());
    EXPECT_EQ(runs(p->id()), before[p->id()] + (shouldRun ? 1 : 0)) << p->id();
  }
  EXPECT_EQ(report.ran.size(), s.net.processors().size() - 3);
  for (auto* id : {"select_m3", "select_0", "select_p3"})
    EXPECT_EQ(s.net.find(id)->property("current")->toJson(), 4) << id;
}

TEST(MotionEdgesOnSlices, ALegendColourReRunsOnlyTheLegendAndDownstream) {
  SlicePattern s;
  s.evaluator.evaluate(s.ctx);
  const auto image = s.canvas->image();
  set(s.net, "legend.text_color", "#ffcc00");
  auto report = s.evaluator.evaluate(s.ctx);
  ASSERT_EQ(report.ran.size(), 2u);
  EXPECT_EQ(report.ran[0]->id(), "legend");
  EXPECT_EQ(report.ran[1]->id(), "canvas");
  EXPECT_NE(s.canvas->image()->colors(), image->colors()) << "the legend looks different";
  set(s.net, "legend.current_color", "#ff00ff");
  set(s.net, "legend.cold_ramp", nlohmann::json::array({{{"pos", 0}, {"color", {1, 1, 1, 1}}}}));
  report = s.evaluator.evaluate(s.ctx);
  EXPECT_EQ(report.ran.size(), 2u);
  // Nothing changed: nothing runs.
  EXPECT_TRUE(s.evaluator.evaluate(s.ctx).ran.empty());
}
