// Background: premultiplied "over" of the input onto a colour or a vertical
// gradient, depth kept from the input. Runs on the CPU (no GL context needed).
#include <gtest/gtest.h>

#include <memory>

#include "base/background/background.h"
#include "base/canvas/canvas.h"
#include "volume/tests/gl/test_raycaster_support.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"

namespace voxflow::test {
namespace {

class GivenImage : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"GivenImage", "Given image", "Test", "Emits a given image."};
  explicit GivenImage(std::shared_ptr<const Image> i) : Processor(processorInfo), image(std::move(i)) { addPort(out); }
  std::shared_ptr<const Image> image;
  ImageOutport out{"image"};

 protected:
  void process(EvaluationContext&) override { out.setData(image); }
};

struct BackgroundNet {
  Network net;
  Background* background = nullptr;
  Canvas* canvas = nullptr;
  explicit BackgroundNet(std::shared_ptr<const Image> input, glm::ivec2 canvasSize = {4, 3}) {
    background = static_cast<Background*>(&net.add(std::make_unique<Background>(), "background"));
    canvas = static_cast<Canvas*>(&net.add(std::make_unique<Canvas>(), "canvas"));
    if (input) {
      net.add(std::make_unique<GivenImage>(std::move(input)), "input");
      net.connect("input.image", "background.image");
    }
    net.connect("background.image", "canvas.image");
    canvas->setSize(canvasSize);
  }
  std::shared_ptr<const Image> run(const nlohmann::json& props = nlohmann::json::object()) {
    for (auto& [k, v] : props.items()) EXPECT_FALSE(background->property(k)->fromJson(v).has_value()) << k;
    EvaluationContext ctx;  // no GL
    Evaluator(net).evaluate(ctx);
    EXPECT_TRUE(background->status().isReady()) << background->status().toString();
    return canvas->image();
  }
};

TEST(Background, AloneIsThePlainColourAtTheRequestedSizeWithDepthOne) {
  BackgroundNet b(nullptr, {5, 2});
  auto image = b.run({{"color", {0.1, 0.2, 0.3, 1.0}}});
  ASSERT_TRUE(image);
  EXPECT_EQ(image->size(), glm::ivec2(5, 2));
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 5; ++x) {
      EXPECT_EQ(image->color(x, y), glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
      EXPECT_EQ(image->depth(x, y), 1.0f);
    }
}

TEST(Background, GradientRunsFromColourAtTheTopToColour2AtTheBottom) {
  BackgroundNet b(nullptr, {2, 3});
  auto image = b.run({{"mode", "gradient"}, {"color", {1.0, 0.0, 0.0, 1.0}}, {"color2", {0.0, 0.0, 1.0, 1.0}}});
  ASSERT_TRUE(image);
  EXPECT_EQ(image->color(0, 0), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(image->color(1, 1), glm::vec4(0.5f, 0, 0.5f, 1));
  EXPECT_EQ(image->color(0, 2), glm::vec4(0, 0, 1, 1));
}

TEST(Background, ComposesThePremultipliedInputOverItAndKeepsTheDepth) {
  auto input = std::make_shared<Image>(2, 1);
  input->color(0, 0) = {0.25f, 0.0f, 0.0f, 0.5f};  // premultiplied: red at half opacity
  input->depth(0, 0) = 0.3f;
  input->color(1, 0) = glm::vec4(0.0f);  // nothing hit
  input->depth(1, 0) = 1.0f;
  input->setDepthRange({100.0f, 200.0f});
  BackgroundNet b(input, {64, 64});
  auto image = b.run({{"color", {0.0, 0.0, 1.0, 1.0}}});
  ASSERT_TRUE(image);
  EXPECT_EQ(image->size(), glm::ivec2(2, 1));  // the input's size
  EXPECT_EQ(image->color(0, 0), glm::vec4(0.25f, 0.0f, 0.5f, 1.0f));
  EXPECT_EQ(image->depth(0, 0), 0.3f);
  EXPECT_EQ(image->color(1, 0), glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
  EXPECT_EQ(image->depth(1, 0), 1.0f);
  EXPECT_EQ(image->depthRange(), glm::vec2(100.0f, 200.0f));
}

TEST(Background, ATranslucentBackgroundIsPremultipliedToo) {
  auto input = std::make_shared<Image>(1, 1);  // transparent
  BackgroundNet b(input);
  auto image = b.run({{"color", {1.0, 0.5, 0.0, 0.5}}});
  ASSERT_TRUE(image);
  EXPECT_EQ(image->color(0, 0), glm::vec4(0.5f, 0.25f, 0.0f, 0.5f));
}

}  // namespace
}  // namespace voxflow::test
