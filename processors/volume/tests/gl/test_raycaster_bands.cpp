// Under a deadline (the editor's frame budget) the RayCaster renders in bands
// of rows across evaluations: the canvas keeps the previous picture until
// the last band is done, the finished picture equals the one-draw render
// exactly, and a change in between starts the picture over.
#include <gtest/gtest.h>

#include <chrono>

#include "volume/tests/gl/test_raycaster_support.h"
#include "voxflow/properties/camera_property.h"
#include "phantoms/phantom.h"

namespace voxflow::test {
namespace {

class RayCasterBands : public RayCasterGlTest {
 protected:
  // Evaluates under a deadline that has already passed (one band per
  // evaluation) until complete; returns the number of evaluations.
  int renderInBands(int maxEvaluations = 10000) {
    EvaluationContext ctx = ctx_;
    int n = 0;
    for (; n < maxEvaluations; ++n) {
      ctx.deadline = std::chrono::steady_clock::now();
      if (evaluator_->evaluate(ctx).complete) break;
    }
    return n + 1;
  }

  static void expectEqual(const Image& a, const Image& b) {
    ASSERT_EQ(a.size(), b.size());
    int differing = 0, visible = 0;
    for (std::size_t i = 0; i < a.colors().size(); ++i) {
      differing += a.colors()[i] != b.colors()[i] || a.depths()[i] != b.depths()[i];
      visible += a.colors()[i].a > 0.05f;
    }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(visible, 100) << "nothing was drawn: the comparison proves nothing";
    EXPECT_EQ(a.depthRange(), b.depthRange());
  }

  void expectBandsEqualOneDraw(const nlohmann::json& settings, int size) {
    SCOPED_TRACE(settings.dump() + " at " + std::to_string(size));
    build(makePhantom(Phantom::Heart, 48).step(0), size);
    for (auto& [key, value] : settings.items()) set(key, value);
    const auto oneDraw = render();
    ASSERT_TRUE(oneDraw);
    // The same picture again, in bands: a camera turn and back makes it new.
    Camera camera = static_cast<CameraProperty*>(raycaster_->property("camera"))->get();
    const Camera original = camera;
    camera.eye = glm::vec3(camera.eye.z, camera.eye.y, -camera.eye.x);
    set("camera", camera);
    render();
    set("camera", original);
    const int evaluations = renderInBands();
    EXPECT_GT(evaluations, 2) << "not split into bands";
    ASSERT_TRUE(raycaster_->status().isReady()) << raycaster_->status().toString();
    expectEqual(*canvas_->image(), *oneDraw);
  }
};

TEST_F(RayCasterBands, TheFinishedBandedPictureEqualsTheOneDrawRender) {
  expectBandsEqualOneDraw({{"mode", "dvr"}, {"shading", "phong"}}, 96);
  expectBandsEqualOneDraw({{"mode", "mip"}}, 77);  // rows not a multiple of a band
  expectBandsEqualOneDraw({{"mode", "iso"}, {"iso_value", 0.4}}, 64);
}

TEST_F(RayCasterBands, TheCanvasKeepsThePreviousPictureUntilTheLastBand) {
  build(makePhantom(Phantom::Heart, 48).step(0), 96);
  const auto before = render();
  ASSERT_TRUE(before);
  set("iso_value", 0.3);
  set("mode", "iso");
  EvaluationContext ctx = ctx_;
  ctx.deadline = std::chrono::steady_clock::now();
  const auto report = evaluator_->evaluate(ctx);
  EXPECT_FALSE(report.complete);
  ASSERT_EQ(report.unfinished.size(), 1u);
  EXPECT_EQ(report.unfinished[0], raycaster_);
  const auto status = raycaster_->status();
  EXPECT_TRUE(status.isWorking()) << status.toString();
  EXPECT_GT(status.fraction(), 0.0f);
  EXPECT_LT(status.fraction(), 1.0f);
  EXPECT_NE(status.reason().find("rows"), std::string::npos) << status.toString();
  EXPECT_EQ(canvas_->image(), before);  // the same object: the canvas did not re-run
}

TEST_F(RayCasterBands, AChangeBetweenBandsStartsThePictureOver) {
  build(makePhantom(Phantom::Heart, 48).step(0), 96);
  set("mode", "mip");
  render();
  // Half the bands with one transfer function, then another: the result must
  // be the second one's picture everywhere, not a mix.
  set("transfer_function", whiteRampTf());
  EvaluationContext ctx = ctx_;
  for (int i = 0; i < 3; ++i) {
    ctx.deadline = std::chrono::steady_clock::now();
    evaluator_->evaluate(ctx);
  }
  ASSERT_TRUE(raycaster_->hasUnfinishedWork());
  const nlohmann::json red = nlohmann::json::array({{{"pos", 0.0}, {"color", {1.0, 0.0, 0.0, 0.0}}},
                                                    {{"pos", 1.0}, {"color", {1.0, 0.0, 0.0, 1.0}}}});
  set("transfer_function", red);
  renderInBands();
  const auto banded = canvas_->image();
  ASSERT_TRUE(banded);
  // The one-draw render of the same settings (a change, then back, forces it).
  set("transfer_function", whiteRampTf());
  render();
  set("transfer_function", red);
  const auto oneDraw = render();
  expectEqual(*banded, *oneDraw);
}

}  // namespace
}  // namespace voxflow::test
