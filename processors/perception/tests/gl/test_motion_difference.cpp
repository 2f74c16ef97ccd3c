// The figure workspaces rendered headlessly, and what their images must
// show: fig1-difference's three disjoint pixel sets (current only = red x
// brightness, succeeding only = green x brightness, intersection = the
// current image as is) with the ball moving the known way; the atomic
// fig1-motion-edges equal to the one-node version (within a float ulp); and
// every motion workspace rendering.
#include <gtest/gtest.h>

#include <filesystem>

#include "base/canvas/canvas.h"
#include "perception/difference_compositor/difference_compositor.h"
#include "standard_modules.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "phantoms/golf_ball.h"
#include "voxflow/plugin/processor_registry.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;

namespace {

const std::filesystem::path kWorkspaces = std::filesystem::path(VOXFLOW_SOURCE_DIR) / "workspaces";

class MotionWorkspaces : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = gl::createHeadlessContext();
    ctx_.gl = context_.get();
    ctx_.volumeTextures = &textures_;
    registerStandardModules(loader_, modules_);
  }
  void TearDown() override {
    loaded_.clear();
    textures_.clear();
  }
  // Loads and renders a workspace with every canvas at `size`.
  Network& render(const std::string& name, glm::ivec2 size) {
    auto ws = loadWorkspace(kWorkspaces / (name + ".json"), registry_);
    for (const auto& p : ws.problems) ADD_FAILURE() << name << ": " << p.toString();
    Network& net = *ws.network;
    loaded_.push_back(std::move(ws.network));
    for (auto& p : net.processors())
      if (auto* c = dynamic_cast<Canvas*>(p.get())) c->setSize(size);
    Evaluator(net).evaluate(ctx_);
    for (auto& p : net.processors())
      if (auto* c = dynamic_cast<Canvas*>(p.get())) {
        EXPECT_TRUE(c->image()) << name << ": canvas " << c->id() << ": " << c->status().toString();
      }
    return net;
  }
  static const Image& out(const Network& net, const std::string& id) {
    auto data = static_cast<ImageOutport*>(net.find(id)->outport("image"))->data();
    if (!data) throw std::runtime_error(id + " has no image: " + net.find(id)->status().toString());
    return *data;
  }

  std::unique_ptr<gl::Context> context_;
  gl::VolumeTextures textures_;
  EvaluationContext ctx_;
  ModuleRegistry modules_;
  ProcessorRegistry& registry_ = modules_.processors();
  PluginLoader loader_;
  std::vector<std::unique_ptr<Network>> loaded_;
};

}  // namespace

TEST_F(MotionWorkspaces, Fig1DifferenceSplitsThePixelsIntoTheThreeSetsByTheRule) {
  constexpr int kSize = 256;
  Network& net = render("fig1-difference", {kSize, kSize});
  const Image& current = out(net, "render_0");
  const Image& succeeding = out(net, "render_p1");
  const Image& diff = out(net, "difference");
  image_rules::CoverageRule rule;
  rule.test = image_rules::CoverageRule::Test::Alpha;
  rule.tolerance = 0.02f;  // as the workspace sets it
  const glm::vec4 red(1, 0, 0, 1), green(0, 1, 0, 1);
  int counts[4] = {0, 0, 0, 0};
  glm::vec2 centroid[4] = {};
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const glm::vec4 c = current.color(x, y), s = succeeding.color(x, y), d = diff.color(x, y);
      const auto set = classifyDifference(c, s, rule);
      counts[int(set)]++;
      centroid[int(set)] += glm::vec2(x, y);
      switch (set) {
        case DifferenceSet::Neither: ASSERT_EQ(d, c) << x << "," << y; break;
        case DifferenceSet::CurrentOnly: {
          // brightness x red: the straight colour is (luminance, 0, 0) at the pixel's alpha
          ASSERT_EQ(d, tintByBrightness(c, red)) << x << "," << y;
          ASSERT_NEAR(d.r / d.a, image_rules::brightness(c) / c.a, 1e-5f);
          ASSERT_EQ(d.g, 0.0f);
          break;
        }
        case DifferenceSet::SucceedingOnly:
          ASSERT_EQ(d, tintByBrightness(s, green)) << x << "," << y;
          ASSERT_EQ(d.r, 0.0f);
          break;
        case DifferenceSet::Both: ASSERT_EQ(d, c) << x << "," << y; break;
      }
    }
  const int currentOnly = counts[int(DifferenceSet::CurrentOnly)];
  const int succeedingOnly = counts[int(DifferenceSet::SucceedingOnly)];
  const int both = counts[int(DifferenceSet::Both)];
  std::cout << "current only " << currentOnly << ", succeeding only " << succeedingOnly << ", both " << both << "\n";
  // A step moves the ball by 0.1 of the volume, its diameter is 0.28: much overlaps.
  EXPECT_GT(both, currentOnly);
  EXPECT_GT(currentOnly, 1000);
  EXPECT_NEAR(float(currentOnly) / succeedingOnly, 1.0f, 0.15f);
  // The ball moves right and up (+x, +y in the model; up is -y in the image):
  // the succeeding-only crescent lies right of and above the current-only one.
  const glm::vec2 cOnly = centroid[int(DifferenceSet::CurrentOnly)] / float(currentOnly);
  const glm::vec2 sOnly = centroid[int(DifferenceSet::SucceedingOnly)] / float(succeedingOnly);
  const glm::vec3 step = GolfBallGeometry{}.offsetPerStep();
  const glm::vec2 motion = glm::normalize(glm::vec2(step.x, -step.y));
  const glm::vec2 seen = glm::normalize(sOnly - cOnly);
  EXPECT_GT(glm::dot(seen, motion), 0.98f) << "seen " << seen.x << "," << seen.y;
}

TEST_F(MotionWorkspaces, AtomicFig1EqualsTheOneNodeVersion) {
  Network& atomic = render("fig1-motion-edges", {256, 256});
  Network& node = render("fig1-motion-edges-node", {256, 256});
  const Image& a = out(atomic, "legend");
  const Image& b = out(node, "legend");
  int differ = 0;
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.colors().size(); ++i) {
    const glm::vec4 d = glm::abs(a.colors()[i] - b.colors()[i]);
    worst = std::max(worst, std::max(std::max(d.r, d.g), std::max(d.b, d.a)));
    differ += a.colors()[i] != b.colors()[i];
  }
  // The atomic workspace spells the ramp's colours as decimals: equal to
  // the last bit of a float, not always to the bit.
  std::cout << differ << " pixels differ, by at most " << worst << "\n";
  EXPECT_LE(worst, 1e-6f);
  EXPECT_EQ(a.depths(), b.depths());
  // And it shows something: the ball and six rings of edges on black.
  int lit = 0;
  for (const auto& c : a.colors()) lit += c.r + c.g + c.b > 0.1f;
  EXPECT_GT(lit, 5000);
}

TEST_F(MotionWorkspaces, HeartWorkspacesRender) {
  for (const char* name : {"fig4-heart-edges", "fig4-heart-difference"}) {
    Network& net = render(name, {520, 346});
    const Image& mosaic = out(net, "mosaic");
    EXPECT_EQ(mosaic.size(), glm::ivec2(520, 346)) << name;
  }
}

TEST_F(MotionWorkspaces, RealFmriWorkspaceRendersAndShowsAlmostNoMotion) {
  const auto data = std::filesystem::path(VOXFLOW_SOURCE_DIR) / "data-cache/fmri/example4d.nii.gz";
  if (!std::filesystem::exists(data)) GTEST_SKIP() << data << " is missing: run scripts/fetch-data.sh";
  Network& net = render("fmri-motion", {520, 296});
  // The two volumes of the example are 2 s apart and nearly identical: of
  // the pixels covered in either, under 2% are covered in one only.
  image_rules::CoverageRule rule;
  rule.test = image_rules::CoverageRule::Test::Alpha;
  int covered = 0, differing = 0;
  for (int i = 1; i <= 10; ++i) {
    const Image& c = out(net, "slice" + std::to_string(i) + "_t");
    const Image& s = out(net, "slice" + std::to_string(i) + "_next");
    for (std::size_t k = 0; k < c.colors().size(); ++k) {
      const auto set = classifyDifference(c.colors()[k], s.colors()[k], rule);
      covered += set != DifferenceSet::Neither;
      differing += set == DifferenceSet::CurrentOnly || set == DifferenceSet::SucceedingOnly;
    }
  }
  std::cout << "fMRI: " << differing << " of " << covered << " covered pixels differ between the two steps\n";
  EXPECT_GT(covered, 20000);
  EXPECT_LT(differing, covered / 50);
}
