// LabelLegend: one swatch per label in exactly the label's colour, hidden
// labels and labels the volume does not hold left out (unless asked for),
// the panel where `position` puts it, and the rest of the picture unchanged.
#include <gtest/gtest.h>

#include <set>

#include "labels/label_legend/label_legend.h"
#include "labels/tests/label_volumes.h"
#include "voxflow/graph/network.h"

namespace voxflow::test {
namespace {

class GivenPicture : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"GivenPicture", "Given picture", "Test", "Emits an image."};
  GivenPicture() : Processor(processorInfo) { addPort(out); }
  ImageOutport out{"image"};

 protected:
  void process(EvaluationContext&) override {
    out.setData(std::make_shared<const Image>(240, 160, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), 0.3f));
  }
};

int pixelsOf(const Image& image, glm::vec3 colour) {
  int n = 0;
  for (const glm::vec4& c : image.colors()) n += c == glm::vec4(colour, 1.0f) ? 1 : 0;
  return n;
}

TEST(LabelLegend, ASwatchPerShownLabelInItsColour) {
  const glm::vec3 a(1.0f, 0.0f, 0.0f), b(0.0f, 1.0f, 0.0f), c(0.0f, 0.0f, 1.0f);
  // Labels 1 and 2 stored, 3 only named.
  const auto v = labelMap({4, 1, 1}, glm::vec3(1.0f), {namedLabel(1, "a", a), namedLabel(2, "b", b), namedLabel(3, "c", c)},
                          [](int x, int, int) { return x < 2 ? 1 : 2; });
  Network net;
  net.add(std::make_unique<GivenPicture>(), "picture");
  net.add(std::make_unique<GivenLabels>(v), "labels");
  auto& legend = static_cast<LabelLegend&>(net.add(std::make_unique<LabelLegend>(), "legend"));
  net.connect("picture.image", "legend.image");
  net.connect("labels.volume", "legend.labels");
  auto run = [&] {
    EvaluationContext ctx;
    legend.run(ctx);
    EXPECT_TRUE(legend.status().isReady()) << legend.status().toString();
    return std::static_pointer_cast<const Image>(legend.outport("image")->anyData());
  };
  EvaluationContext ctx;
  net.find("picture")->run(ctx);
  net.find("labels")->run(ctx);

  auto image = run();
  ASSERT_TRUE(image);
  EXPECT_GT(pixelsOf(*image, a), 50);
  EXPECT_GT(pixelsOf(*image, b), 50);
  EXPECT_EQ(pixelsOf(*image, c), 0) << "not in the volume";
  EXPECT_EQ(pixelsOf(*image, a), pixelsOf(*image, b)) << "swatches of one size";
  // The panel at the top right, the rest of the picture and all depth as they were.
  const glm::ivec4 panel = legend.panel();
  EXPECT_EQ(panel.x + panel.z, 240 - 8);
  EXPECT_EQ(panel.y, 8);
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 240; ++x) {
      EXPECT_EQ(image->depth(x, y), 0.3f);
      const bool inPanel = x >= panel.x && x < panel.x + panel.z && y >= panel.y && y < panel.y + panel.w;
      if (!inPanel) {
        ASSERT_EQ(image->color(x, y), glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)) << x << "," << y;
      }
    }
  const int twoRows = panel.w;

  // Hidden and recoloured through the settings; every named label on request.
  ASSERT_FALSE(legend.property("label_settings")
                   ->fromJson(R"([{"label": "a", "visible": false}, {"label": 2, "color": [1, 1, 0]}])")
                   .has_value());
  ASSERT_FALSE(legend.property("present_only")->fromJson(false).has_value());
  image = run();
  EXPECT_EQ(pixelsOf(*image, a), 0) << "hidden";
  EXPECT_EQ(pixelsOf(*image, b), 0) << "recoloured";
  EXPECT_GT(pixelsOf(*image, {1, 1, 0}), 50);
  EXPECT_GT(pixelsOf(*image, c), 50) << "named, shown with present_only off";
  EXPECT_EQ(legend.panel().w, twoRows) << "still two rows: b and c";
}

}  // namespace
}  // namespace voxflow::test
