// MotionLegend: draws a key with the colours of the time offsets (and of
// the difference sets) into a panel in the chosen corner, leaves every
// other pixel alone, and passes the image through untouched when off.
#include <gtest/gtest.h>

#include "perception/tests/unit/test_motion_helpers.h"
#include "voxflow/graph/evaluator.h"

using namespace voxflow;
using namespace voxflow::motion_test;

namespace {

struct Legend {
  Network net;
  ImageSource& src = add<ImageSource>(net, "src");
  MotionLegend& legend = add<MotionLegend>(net, "legend");
  Canvas& canvas = add<Canvas>(net, "canvas");
  Evaluator evaluator{net};
  EvaluationContext ctx;
  Legend() {
    src.fill = glm::vec4(0.1f, 0.1f, 0.1f, 1.0f);
    net.connect("src.image", "legend.image");
    net.connect("legend.image", "canvas.image");
    canvas.setSize({320, 240});
  }
  const Image& run() {
    evaluator.evaluate(ctx);
    return *canvas.image();
  }
  const Image& input() const { return *static_cast<ImageOutport*>(src.outport("image"))->data(); }
};

// Whether some pixel inside `panel` (x, y, w, h) has this straight colour (opaque).
bool panelHas(const Image& img, glm::ivec4 panel, glm::vec4 straight, float tol = 0.02f) {
  for (int y = panel.y; y < panel.y + panel.w; ++y)
    for (int x = panel.x; x < panel.x + panel.z; ++x) {
      const glm::vec4 c = img.color(x, y);
      if (glm::all(glm::lessThanEqual(glm::abs(c - straight), glm::vec4(tol)))) return true;
    }
  return false;
}

}  // namespace

TEST(MotionLegend, KeyOfTheTimeOffsetsInItsCorner) {
  Legend l;
  const Image& out = l.run();
  const glm::ivec4 panel = l.legend.lastPanel();
  // Top right, inside the image, big enough for seven rows of text.
  EXPECT_GT(panel.x, 160);
  EXPECT_LT(panel.y, 20);
  EXPECT_LE(panel.x + panel.z, 320);
  EXPECT_GE(panel.w, 7 * 13);
  // Every offset's colour is in the panel: t-3 .. t-1 cold, t+1 .. t+3 warm.
  for (int o : {-3, -2, -1, 1, 2, 3}) {
    const glm::vec4 c = motion::offsetColor(o, 3, 3, motion::defaultColdRamp(), motion::defaultWarmRamp());
    // Over the panel's translucent black: the swatch lines are opaque at their centre.
    EXPECT_TRUE(panelHas(out, panel, c)) << motion::offsetLabel(o);
  }
  // Outside the panel nothing changed.
  const Image& in = l.input();
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      const bool inside = x >= panel.x && x < panel.x + panel.z && y >= panel.y && y < panel.y + panel.w;
      if (!inside) {
        ASSERT_EQ(out.color(x, y), in.color(x, y)) << x << "," << y;
      }
    }
  EXPECT_EQ(out.depths(), in.depths());
}

TEST(MotionLegend, DifferenceColoursAndCorners) {
  Legend l;
  set(l.net, "legend.content", "difference");
  set(l.net, "legend.current_color", "#ff0000");
  set(l.net, "legend.succeeding_color", "#00ff00");
  for (const char* corner : {"top_left", "top_right", "bottom_left", "bottom_right"}) {
    set(l.net, "legend.position", corner);
    const Image& out = l.run();
    const glm::ivec4 p = l.legend.lastPanel();
    EXPECT_GE(p.x, 0) << corner;
    EXPECT_GE(p.y, 0) << corner;
    EXPECT_LE(p.x + p.z, 320) << corner;
    EXPECT_LE(p.y + p.w, 240) << corner;
    EXPECT_TRUE(panelHas(out, p, {1, 0, 0, 1})) << corner;
    EXPECT_TRUE(panelHas(out, p, {0, 1, 0, 1})) << corner;
  }
  const glm::ivec4 p = l.legend.lastPanel();
  EXPECT_GT(p.x, 100);  // bottom right
  EXPECT_GT(p.y, 120);
  // Both keys: taller.
  set(l.net, "legend.content", "both");
  l.run();
  EXPECT_GT(l.legend.lastPanel().w, p.w + 50);
}

TEST(MotionLegend, OffPassesTheImageThrough) {
  Legend l;
  set(l.net, "legend.enabled", false);
  l.run();
  EXPECT_EQ(l.canvas.image(), static_cast<ImageOutport*>(l.src.outport("image"))->data());  // the same object
}

TEST(MotionLegend, StepFromTheNetworksTimeNeedsNoLink) {
  // A selector drives the network's time; the legend, unlinked, shows it
  // when step_from = time, and keeps its own `current` otherwise.
  Legend l;
  auto& selector = add<TimeStepSelector>(l.net, "select");
  set(l.net, "legend.title", "t = {t}");
  set(l.net, "legend.step_from", "time");
  l.net.setTime(6);
  l.run();
  EXPECT_EQ(l.net.findProperty("legend.current")->toJson(), 6);
  static_cast<IntProperty*>(selector.property("current"))->set(2);  // as the slider does
  const Image at2 = l.run();
  EXPECT_EQ(l.net.findProperty("legend.current")->toJson(), 2);
  // The picture is that of a legend told t = 2 directly.
  Legend direct;
  set(direct.net, "legend.title", "t = {t}");
  set(direct.net, "legend.current", 2);
  EXPECT_EQ(direct.run().colors(), at2.colors());
  set(l.net, "legend.step_from", "current");
  set(l.net, "legend.current", 9);
  l.net.setTime(4);
  l.run();
  EXPECT_EQ(l.net.findProperty("legend.current")->toJson(), 9);
}
