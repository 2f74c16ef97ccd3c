// DepthDarkening, loaded from the built plugin, in a network on an image
// with known depth: a near square (depth 0.2) in front of a far plane
// (depth 0.8). What lies behind its surroundings (the far plane next to the
// square's silhouette) darkens, more the closer to the edge; what is in
// front, and what is further than the blur reaches, does not change.
#include <gtest/gtest.h>

#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/plugin/processor_registry.h"

using namespace voxflow;

namespace {

constexpr int kSize = 64, kLo = 24, kHi = 40;  // the square covers [24, 40)^2
const glm::vec4 kGrey(0.5f, 0.5f, 0.5f, 1.0f);

class SquareSource : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"SquareSource", "Square Source", "Test", "A square before a plane."};
  SquareSource() : Processor(processorInfo) { addPort(out); }
  ImageOutport out{"image"};

 protected:
  void process(EvaluationContext&) override {
    auto img = std::make_shared<Image>(kSize, kSize, kGrey, 0.8f);
    for (int y = kLo; y < kHi; ++y)
      for (int x = kLo; x < kHi; ++x) img->depth(x, y) = 0.2f;
    out.setData(std::move(img));
  }
};

class ImageSink : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"ImageSink", "Image Sink", "Test", "Keeps an image.", true};
  ImageSink() : Processor(processorInfo) { addPort(in); }
  ImageInport in{"image"};
  std::shared_ptr<const Image> last;

 protected:
  void process(EvaluationContext&) override { last = in.data(); }
};

struct Fixture {
  ModuleRegistry modules;
  ProcessorRegistry& registry = modules.processors();
  PluginLoader loader;
  Network net;
  ImageSink* sink = nullptr;
  Processor* darkening = nullptr;
  Fixture() {
    loader.load(PLUGIN_FILE, modules);
    net.add(std::make_unique<SquareSource>(), "source");
    darkening = &net.add(registry.create("DepthDarkening"), "darkening");
    auto s = std::make_unique<ImageSink>();
    sink = s.get();
    net.add(std::move(s), "sink");
    net.connect("source.image", "darkening.image");
    net.connect("darkening.image", "sink.image");
    EXPECT_FALSE(darkening->property("sigma")->fromJson(4.0));  // reaches 12 px
  }
  const Image& run() {
    EvaluationContext ctx;
    Evaluator(net).evaluate(ctx);
    EXPECT_TRUE(sink->last) << darkening->status().toString();
    return *sink->last;
  }
};

}  // namespace

TEST(DepthDarkening, DarkensTheFarPlaneAlongTheSilhouetteOnly) {
  Fixture f;
  const Image& out = f.run();
  const int y = (kLo + kHi) / 2;
  // Just outside the left edge: behind the square's neighbourhood.
  EXPECT_LT(out.color(kLo - 1, y).r, 0.4f);
  // Darker nearer the edge.
  EXPECT_LT(out.color(kLo - 1, y).r, out.color(kLo - 4, y).r);
  EXPECT_LT(out.color(kLo - 4, y).r, out.color(kLo - 8, y).r);
  // Beyond the blur's reach (3 sigma = 12 px): unchanged.
  EXPECT_EQ(out.color(4, 4), kGrey);
  // The near square lies in front of its surroundings: unchanged.
  for (int x = kLo; x < kHi; ++x) EXPECT_EQ(out.color(x, y), kGrey) << x;
  // Alpha and depth pass through.
  EXPECT_EQ(out.color(kLo - 1, y).a, 1.0f);
  EXPECT_EQ(out.depth(kLo - 1, y), 0.8f);
  EXPECT_EQ(out.depth(y, y), 0.2f);
}

TEST(DepthDarkening, StrengthZeroChangesNothing) {
  Fixture f;
  ASSERT_FALSE(f.darkening->property("strength")->fromJson(0.0));
  const Image& out = f.run();
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) ASSERT_EQ(out.color(x, y), kGrey) << x << "," << y;
}
