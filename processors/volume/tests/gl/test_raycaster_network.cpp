// The RayCaster in a network: an all-transparent transfer function gives
// exactly the background; an unchanged network runs nothing again and the
// volume is uploaded once; uniform changes re-run without rebuilding the
// shader, mode changes rebuild it; a broken shader file and a missing GL
// context become the error status; the render size follows the canvas; mouse
// events from the canvas drive the camera.
#include <gmock/gmock.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "volume/tests/gl/test_raycaster_support.h"
#include "voxflow/graph/event.h"
#include "phantoms/phantom.h"
#include "volume/volume_source/volume_source.h"

namespace voxflow::test {
namespace {

using ::testing::HasSubstr;

std::shared_ptr<const Volume> vessels() {
  static const auto v = makePhantom(Phantom::Vessels, 48).step(0);
  return v;
}

const nlohmann::json kTransparent = nlohmann::json::array(
    {{{"pos", 0.0}, {"color", {1.0, 0.5, 0.2, 0.0}}}, {{"pos", 1.0}, {"color", {1.0, 1.0, 1.0, 0.0}}}});

TEST_F(RayCasterGlTest, AllTransparentDvrGivesExactlyTheBackground) {
  build(vessels(), 48, /*withBackground=*/true);
  set("transfer_function", kTransparent);
  set(background_, "color", {0.2, 0.3, 0.4, 1.0});
  auto image = render();
  ASSERT_TRUE(image);
  const auto& rendered = *static_cast<ImageOutport*>(raycaster_->outport("image"))->data();
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 48; ++x) {
      ASSERT_EQ(rendered.color(x, y), glm::vec4(0.0f)) << x << "," << y;
      ASSERT_EQ(rendered.depth(x, y), 1.0f);
      ASSERT_EQ(image->color(x, y), glm::vec4(0.2f, 0.3f, 0.4f, 1.0f)) << x << "," << y;
      ASSERT_EQ(image->depth(x, y), 1.0f);
    }
  }
  // With the default transfer function the vessels show, over the same background.
  raycaster_->property("transfer_function")->resetToDefault();
  image = render();
  int covered = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x)
      if (image->depth(x, y) < 1.0f) ++covered;
  EXPECT_GT(covered, 48 * 48 / 20);
}

TEST_F(RayCasterGlTest, AnUnchangedNetworkRunsNothingAgainAndUploadsOnce) {
  net_ = std::make_unique<Network>();
  auto* source = static_cast<VolumeSource*>(&net_->add(std::make_unique<VolumeSource>(), "source"));
  raycaster_ = static_cast<RayCaster*>(&net_->add(std::make_unique<RayCaster>(), "raycaster"));
  background_ = static_cast<Background*>(&net_->add(std::make_unique<Background>(), "background"));
  canvas_ = static_cast<Canvas*>(&net_->add(std::make_unique<Canvas>(), "canvas"));
  net_->connect("source.volume", "raycaster.volume");
  net_->connect("raycaster.image", "background.image");
  net_->connect("background.image", "canvas.image");
  set(source, "phantom_size", 32);
  canvas_->setSize({40, 40});
  evaluator_ = std::make_unique<Evaluator>(*net_);

  auto runs = [&] {
    return std::vector<std::uint64_t>{source->stats().runCount, raycaster_->stats().runCount,
                                      background_->stats().runCount, canvas_->stats().runCount};
  };
  auto report = evaluator_->evaluate(ctx_);
  ASSERT_TRUE(raycaster_->status().isReady()) << raycaster_->status().toString();
  EXPECT_EQ(report.ran.size(), 4u);
  EXPECT_EQ(runs(), (std::vector<std::uint64_t>{1, 1, 1, 1}));
  EXPECT_EQ(textures_.uploadCount(), 1u);
  EXPECT_EQ(raycaster_->packCount(), 1);
  EXPECT_EQ(raycaster_->programBuildCount(), 1);

  report = evaluator_->evaluate(ctx_);  // nothing changed
  EXPECT_TRUE(report.ran.empty());
  EXPECT_EQ(runs(), (std::vector<std::uint64_t>{1, 1, 1, 1}));
  EXPECT_EQ(textures_.uploadCount(), 1u);

  // A uniform-level change re-runs the RayCaster and what follows it, without
  // a new program or upload.
  Camera c = Camera{};
  c.eye = {0.0f, 100.0f, 380.0f};
  set("camera", c);
  report = evaluator_->evaluate(ctx_);
  EXPECT_EQ(runs(), (std::vector<std::uint64_t>{1, 2, 2, 2}));
  EXPECT_EQ(raycaster_->programBuildCount(), 1);
  EXPECT_EQ(textures_.uploadCount(), 1u);
  EXPECT_EQ(raycaster_->packCount(), 1);

  // A new transfer function re-runs the RayCaster (its table is rebuilt),
  // never what depends only on the volume: no reload, upload or repacking.
  set("transfer_function", kTransparent);
  evaluator_->evaluate(ctx_);
  EXPECT_EQ(runs(), (std::vector<std::uint64_t>{1, 3, 3, 3}));
  EXPECT_EQ(textures_.uploadCount(), 1u);
  EXPECT_EQ(raycaster_->packCount(), 1);
  EXPECT_EQ(source->loadCount(), 1);
  raycaster_->property("transfer_function")->resetToDefault();
  evaluator_->evaluate(ctx_);

  // A mode change rebuilds the shader, still on the same textures.
  set("mode", "iso");
  evaluator_->evaluate(ctx_);
  EXPECT_EQ(raycaster_->programBuildCount(), 2);
  EXPECT_EQ(textures_.uploadCount(), 1u);
  EXPECT_EQ(raycaster_->packCount(), 1);

  // Another time step is another volume; going back to the first uploads
  // nothing. ISO samples the volume's own texture: nothing new is packed.
  set(source, "timestep", 3);
  evaluator_->evaluate(ctx_);
  EXPECT_EQ(textures_.uploadCount(), 2u);
  EXPECT_EQ(raycaster_->packCount(), 1);
  set(source, "timestep", 0);
  evaluator_->evaluate(ctx_);
  EXPECT_EQ(textures_.uploadCount(), 2u);
  EXPECT_EQ(raycaster_->packCount(), 1);
  EXPECT_EQ(source->loadCount(), 1);
  // Shaded DVR on step 3 packs it (step 0's packed texture is still there).
  set("mode", "dvr");
  set(source, "timestep", 3);
  evaluator_->evaluate(ctx_);
  EXPECT_EQ(raycaster_->packCount(), 2);
  set(source, "timestep", 0);
  evaluator_->evaluate(ctx_);
  EXPECT_EQ(raycaster_->packCount(), 2);
  EXPECT_EQ(textures_.uploadCount(), 2u);
}

TEST_F(RayCasterGlTest, ABrokenShaderFileIsTheErrorStatusWithFileAndLine) {
  // VOXFLOW_SHADER_DIR overrides the embedded raycaster.frag with a copy
  // whose line 20 is not GLSL.
  const auto dir = std::filesystem::temp_directory_path() / ("voxflow-broken-shader-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "volume" / "raycaster");
  {
    std::ifstream in(std::filesystem::path(VOXFLOW_SOURCE_DIR) / "processors/volume/raycaster/raycaster.frag");
    std::ostringstream text;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) text << (n == 20 ? "this is not GLSL;" : line) << "\n";
    std::ofstream(dir / "volume/raycaster/raycaster.frag") << text.str();
  }
  ::setenv("VOXFLOW_SHADER_DIR", dir.c_str(), 1);
  build(vessels(), 16);
  evaluator_->evaluate(ctx_);
  ::unsetenv("VOXFLOW_SHADER_DIR");
  const ProcessorStatus status = raycaster_->status();
  EXPECT_TRUE(status.isError());
  EXPECT_THAT(status.reason(), HasSubstr("volume/raycaster/raycaster.frag:20"));
  EXPECT_EQ(canvas_->image(), nullptr);

  // Without the override (and after a change that rebuilds it) it renders.
  set("mode", "mip");
  render();
  EXPECT_TRUE(raycaster_->status().isReady());
  std::filesystem::remove_all(dir);
}

TEST(RayCasterWithoutGl, NoContextIsTheErrorStatus) {
  Network net;
  net.add(std::make_unique<GivenVolume>(vessels()), "source");
  auto& raycaster = net.add(std::make_unique<RayCaster>(), "raycaster");
  auto& canvas = net.add(std::make_unique<Canvas>(), "canvas");
  net.connect("source.volume", "raycaster.volume");
  net.connect("raycaster.image", "canvas.image");
  EvaluationContext noGl;
  Evaluator(net).evaluate(noGl);
  EXPECT_TRUE(raycaster.status().isError());
  EXPECT_THAT(raycaster.status().reason(), HasSubstr("RayCaster needs an OpenGL context"));
  EXPECT_EQ(static_cast<Canvas&>(canvas).image(), nullptr);
}

TEST_F(RayCasterGlTest, RendersAtTheCanvasSizeOr512WhenNobodyAsks) {
  build(vessels(), 16);
  canvas_->setSize({80, 48});
  auto image = render();
  ASSERT_TRUE(image);
  EXPECT_EQ(image->size(), glm::ivec2(80, 48));
  // Without a consumer asking, 512 x 512.
  Network alone;
  auto& source = alone.add(std::make_unique<GivenVolume>(vessels()), "source");
  auto& raycaster = alone.add(std::make_unique<RayCaster>(), "raycaster");
  alone.connect("source.volume", "raycaster.volume");
  source.run(ctx_);
  raycaster.run(ctx_);
  ASSERT_TRUE(raycaster.status().isReady()) << raycaster.status().toString();
  EXPECT_EQ(static_cast<ImageOutport*>(raycaster.outport("image"))->data()->size(), glm::ivec2(512, 512));
}

TEST_F(RayCasterGlTest, MouseDragsOnTheCanvasRotateTheCamera) {
  build(vessels(), 32);
  render();
  const Camera before = static_cast<CameraProperty*>(raycaster_->property("camera"))->get();
  MouseEvent press(MouseEvent::Action::Press, {16, 16}, {32, 32}, MouseButton::Left);
  canvas_->propagateEvent(press);
  MouseEvent move(MouseEvent::Action::Move, {24, 16}, {32, 32}, MouseButton::Left);
  canvas_->propagateEvent(move);
  const Camera after = static_cast<CameraProperty*>(raycaster_->property("camera"))->get();
  EXPECT_TRUE(move.isHandled());
  EXPECT_GT(glm::length(after.eye - before.eye), 1.0f);
  EXPECT_NEAR(glm::length(after.eye - after.center), glm::length(before.eye - before.center), 1e-2);
  EXPECT_FALSE(raycaster_->isValid());
  EXPECT_TRUE(render() != nullptr);
}

}  // namespace
TEST_F(RayCasterGlTest, TwoRayCastersOnOneVolumeShareItsUploadAndItsDerivedTexture) {
  net_ = std::make_unique<Network>();
  auto* source = static_cast<VolumeSource*>(&net_->add(std::make_unique<VolumeSource>(), "source"));
  auto* front = static_cast<RayCaster*>(&net_->add(std::make_unique<RayCaster>(), "front"));
  auto* side = static_cast<RayCaster*>(&net_->add(std::make_unique<RayCaster>(), "side"));
  auto* left = static_cast<Canvas*>(&net_->add(std::make_unique<Canvas>(), "left"));
  auto* right = static_cast<Canvas*>(&net_->add(std::make_unique<Canvas>(), "right"));
  net_->connect("source.volume", "front.volume");
  net_->connect("source.volume", "side.volume");
  net_->connect("front.image", "left.image");
  net_->connect("side.image", "right.image");
  set(source, "phantom_size", 32);
  left->setSize({24, 24});
  right->setSize({24, 24});
  evaluator_ = std::make_unique<Evaluator>(*net_);
  evaluator_->evaluate(ctx_);
  ASSERT_TRUE(left->image() && right->image());
  EXPECT_EQ(textures_.uploadCount(), 1u);
  EXPECT_EQ(textures_.derivedCount(), 1u);
  EXPECT_EQ(front->packCount() + side->packCount(), 1);
}

}  // namespace voxflow::test
