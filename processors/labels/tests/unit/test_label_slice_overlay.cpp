// LabelSliceOverlay over a slice view of a known label box: the box's
// inside is its colour at the fill opacity over the view, its outline (one
// or more pixels on its inside edge) is its colour, opaque, everything else
// is the view unchanged; a hidden label leaves the view as it was; the
// labels are sampled nearest, so an enlarged slice shows no blended label.
#include <gtest/gtest.h>

#include "labels/label_slice_overlay/label_slice_overlay.h"
#include "labels/tests/label_volumes.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"

namespace voxflow::test {
namespace {

const glm::vec3 kBoxColour(0.0f, 0.5f, 1.0f);
const glm::vec4 kGrey(0.5f, 0.5f, 0.5f, 1.0f);

// 20 x 10 x 3 voxels; label 1 at x 5..14, y 2..7 (image rows 2..7, rows run down).
std::shared_ptr<Volume> box() {
  return labelMap({20, 10, 3}, glm::vec3(1.0f), {namedLabel(1, "box", kBoxColour)},
                  [](int x, int y, int) { return x >= 5 && x <= 14 && y >= 2 && y <= 7 ? 1 : 0; });
}

bool inBox(int x, int row) { return x >= 5 && x <= 14 && row >= 2 && row <= 7; }

void expectNear(glm::vec4 a, glm::vec4 b, const std::string& where) {
  for (int k = 0; k < 4; ++k) ASSERT_NEAR(a[k], b[k], 1e-6f) << where << " channel " << k;
}

TEST(LabelSliceOverlay, FillAndOutlineOverTheView) {
  const auto v = box();
  const Image under(20, 10, kGrey, 0.25f);
  const LabelStyles styles(*v->labels(), LabelSettings{}, "x");
  for (const int width : {0, 1, 2}) {
    const Image out = overlayLabels(*v, styles, SliceSettings{}, {0.4f, width, 0.15f}, &under, {0, 0});
    ASSERT_EQ(out.size(), glm::ivec2(20, 10));
    for (int row = 0; row < 10; ++row)
      for (int x = 0; x < 20; ++x) {
        const std::string where = std::to_string(x) + "," + std::to_string(row) + " width " + std::to_string(width);
        EXPECT_EQ(out.depth(x, row), 0.25f) << where;  // the view's depth stays
        if (!inBox(x, row)) {
          ASSERT_EQ(out.color(x, row), kGrey) << where;
          continue;
        }
        const int fromEdge = std::min({x - 5, 14 - x, row - 2, 7 - row});
        const float a = fromEdge < width ? 1.0f : 0.4f;
        expectNear(out.color(x, row), glm::vec4(kBoxColour * a, a) + (1.0f - a) * kGrey, where);
      }
  }
}

TEST(LabelSliceOverlay, HiddenLabelsLeaveTheViewAndNeighboursKeepTheirColours) {
  const auto v = labelMap({8, 4, 1}, glm::vec3(1.0f), {namedLabel(1, "a", {1, 0, 0}), namedLabel(3, "b", {0, 0, 1})},
                          [](int x, int, int) { return x < 4 ? 1 : 3; });
  const Image under(8, 4, kGrey);
  const Image hidden = overlayLabels(*v, LabelStyles(*v->labels(), labelSettings(R"([{"label": 1, "visible": false},
                                     {"label": 3, "visible": false}])"), "x"),
                                     SliceSettings{}, {0.4f, 1, 0.15f}, &under, {0, 0});
  EXPECT_EQ(hidden.colors(), under.colors());
  // Enlarged four times (32 x 16 pixels): every pixel is the view, label 1
  // or label 3 over it, opaque or filled; never a colour between 1 and 3.
  const Image big = overlayLabels(*v, LabelStyles(*v->labels(), LabelSettings{}, "x"), SliceSettings{}, {0.4f, 1, 0.15f}, nullptr,
                                  {32, 16});
  ASSERT_EQ(big.size(), glm::ivec2(32, 16));
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      const glm::vec4 c = big.color(x, y);
      const glm::vec3 expected = x < 16 ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
      const bool edge = x == 0 || x == 15 || x == 16 || x == 31 || y == 0 || y == 15;
      const float a = edge ? 1.0f : 0.4f;
      expectNear(c, glm::vec4(expected * a, a), std::to_string(x) + "," + std::to_string(y));
      EXPECT_LT(big.depth(x, y), 1.0f);
    }
}

class GivenImage : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"GivenImage", "Given image", "Test", "Emits an image."};
  GivenImage() : Processor(processorInfo) { addPort(out); }
  ImageOutport out{"image"};

 protected:
  void process(EvaluationContext&) override { out.setData(std::make_shared<const Image>(20, 10, kGrey)); }
};
class ImageSink : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"ImageSink", "Image sink", "Test", "Keeps an image.", true};
  ImageSink() : Processor(processorInfo) { addPort(in); }
  ImageInport in{"image"};
  std::shared_ptr<const Image> image;

 protected:
  void process(EvaluationContext&) override { image = in.data(); }
};

TEST(LabelSliceOverlay, InANetworkOverTheImageItIsGiven) {
  Network net;
  net.add(std::make_unique<GivenLabels>(box()), "labels");
  net.add(std::make_unique<GivenImage>(), "view");
  auto& overlay = net.add(std::make_unique<LabelSliceOverlay>(), "overlay");
  auto& sink = static_cast<ImageSink&>(net.add(std::make_unique<ImageSink>(), "sink"));
  net.connect("labels.volume", "overlay.labels");
  net.connect("view.image", "overlay.image");
  net.connect("overlay.image", "sink.image");
  EvaluationContext ctx;
  Evaluator(net).evaluate(ctx);
  ASSERT_TRUE(overlay.status().isReady()) << overlay.status().toString();
  ASSERT_TRUE(sink.image);
  EXPECT_EQ(sink.image->color(5, 2), glm::vec4(kBoxColour, 1.0f));  // outline corner
  EXPECT_EQ(sink.image->color(0, 0), kGrey);
  // The labels the editor lists: the label map's, every value it holds.
  const auto* settings = dynamic_cast<const LabelSettingsProperty*>(overlay.property("label_settings"));
  ASSERT_TRUE(settings && settings->available());
  EXPECT_EQ(*settings->available(), LabelStyles::presentLabels(*box(), "x"));
  // A settings typo is the error status, naming the property.
  ASSERT_FALSE(overlay.property("label_settings")->fromJson(R"([{"label": "bx"}])").has_value());
  Evaluator(net).evaluate(ctx);
  EXPECT_NE(overlay.status().toString().find("LabelSliceOverlay 'label_settings'"), std::string::npos)
      << overlay.status().toString();
  // Still listed, so that the editor shows the labels there are beside the typo.
  EXPECT_TRUE(settings->available());
}

}  // namespace
}  // namespace voxflow::test
