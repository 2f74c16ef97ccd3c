// DepthLegend: the numbers it prints and where it draws.
#include <gtest/gtest.h>

#include "base/canvas/canvas.h"
#include "perception/depth_crosshair/depth_crosshair.h"
#include "perception/depth_legend/depth_legend.h"
#include "perception/draw/text.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"

using namespace voxflow;

namespace {

class ImageSource : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"TestImageSource", "Test Image Source", "Test", "Emits an image."};
  ImageSource() : Processor(processorInfo) { addPort(out); }
  ImageOutport out{"image"};
  std::shared_ptr<const Image> image;

 protected:
  void process(EvaluationContext&) override { out.setData(image); }
};

// Two vessels at 0.25 (x 40..49) and 0.75 (x 120..129) on a 256 x 192 image
// spanning 300..500 mm.
std::shared_ptr<Image> twoVessels() {
  auto img = std::make_shared<Image>(256, 192, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), 1.0f);
  img->setDepthRange({300.0f, 500.0f});
  for (int y = 0; y < 192; ++y) {
    for (int x = 40; x < 50; ++x) img->depth(x, y) = 0.25f;
    for (int x = 120; x < 130; ++x) img->depth(x, y) = 0.75f;
  }
  return img;
}

struct Net {
  Network net;
  ImageSource& src = static_cast<ImageSource&>(net.add(std::make_unique<ImageSource>(), "src"));
  DepthCrosshair& cross = static_cast<DepthCrosshair&>(net.add(std::make_unique<DepthCrosshair>(), "crosshair"));
  DepthLegend& legend = static_cast<DepthLegend&>(net.add(std::make_unique<DepthLegend>(), "legend"));
  Canvas& canvas = static_cast<Canvas&>(net.add(std::make_unique<Canvas>(), "canvas"));
  Evaluator evaluator{net};
  EvaluationContext ctx;
  Net() {
    src.image = twoVessels();
    canvas.setSize({256, 192});
    net.connect("src.image", "crosshair.image");
    net.connect("crosshair.image", "legend.image");
    net.connect("crosshair.depths", "legend.depths");
    net.connect("legend.image", "canvas.image");
    cross.property("position")->setFromString("0.7,0.8");
  }
  const Image& evaluate() {
    evaluator.evaluate(ctx);
    return *canvas.image();
  }
  const CrosshairDepths& depths() {
    return *static_cast<const CrosshairDepthsOutport*>(cross.outport("depths"))->data();
  }
};

}  // namespace

TEST(DepthLegend, ListsTheDepthsUnderTheCursorInMillimetresAndSaysRelativeColoursHoldHereOnly) {
  Net n;
  n.evaluate();
  auto lines = DepthLegend::textLines(n.depths(), 8);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[1], "350.0 mm");
  EXPECT_EQ(lines[2], "450.0 mm");
  EXPECT_NE(lines[3].find("valid for this"), std::string::npos);
  EXPECT_NE(lines[4].find("cursor position only"), std::string::npos);
  n.cross.property("mapping")->setFromString("absolute");
  n.evaluate();
  lines = DepthLegend::textLines(n.depths(), 1);
  EXPECT_EQ(lines[1], "350.0 mm");
  EXPECT_EQ(lines[2], "+ 1 more");
  EXPECT_EQ(lines.back(), "Absolute: 300.0 mm (near) to 500.0 mm");
  EXPECT_EQ(formatDepthRange(366.04f, 369.01f), "366.0 - 369.0 mm");
}

TEST(DepthLegend, DrawsOnlyInsideItsPanelInTheChosenCornerAndCanBeSwitchedOff) {
  Net n;
  n.evaluate();
  const auto crossImage = static_cast<const ImageOutport*>(n.cross.outport("image"))->data();
  const Image& out = *n.canvas.image();
  // Bounding box of the changed pixels: the top-left corner only.
  glm::ivec2 lo(10000), hi(-1);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x)
      if (out.color(x, y) != crossImage->color(x, y)) lo = glm::min(lo, {x, y}), hi = glm::max(hi, {x, y});
  ASSERT_GE(hi.x, 0) << "nothing drawn";
  EXPECT_EQ(lo, glm::ivec2(8, 8));
  EXPECT_LT(hi.x, 256);
  EXPECT_LT(hi.y, 192);
  EXPECT_GT(hi.x - lo.x, draw::textSize("Depth under the cross-hair").x);
  EXPECT_EQ(out.depths(), crossImage->depths());
  n.legend.property("corner")->setFromString("bottom-right");
  const Image& br = n.evaluate();
  EXPECT_EQ(br.color(10, 10), crossImage->color(10, 10));
  EXPECT_NE(br.color(244, 180), crossImage->color(244, 180));
  n.legend.property("enabled")->setFromString("false");
  n.evaluate();
  EXPECT_EQ(n.canvas.image(), crossImage);  // passed on as is
}
