// Runs @NAME@ on a slice of the golf-ball phantom through a real network:
// VolumeSource -> SliceRenderer -> @NAME@ -> Canvas, from the built plugin.
#include <gtest/gtest.h>

#include "base/canvas/canvas.h"
#include "standard_modules.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/plugin/processor_registry.h"

using namespace voxflow;

namespace {

struct Fixture {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  Network net;
  Canvas* canvas = nullptr;
  Fixture() {
    registerStandardModules(loader, registryModules);
    loader.load(PLUGIN_FILE, registryModules);
    net.add(registry.create("VolumeSource"), "source");
    net.add(registry.create("SliceRenderer"), "slice");
    net.add(registry.create("@NAME@"), "proc");
    canvas = static_cast<Canvas*>(&net.add(registry.create("Canvas"), "canvas"));
    canvas->setSize({64, 64});
    EXPECT_FALSE(net.find("source")->property("phantom_size")->fromJson(32));
    net.connect("source.volume", "slice.volume");
    net.connect("slice.image", "proc.image");
    net.connect("proc.image", "canvas.image");
  }
  void run() {
    Evaluator evaluator(net);
    EvaluationContext ctx;  // CPU only: no GL needed
    evaluator.evaluate(ctx);
  }
  std::shared_ptr<const Image> input() const {
    return static_cast<const ImageOutport*>(net.find("slice")->outport("image"))->data();
  }
};

}  // namespace

TEST(@NAME@, TintsTheSliceAndKeepsAlphaAndDepth) {
  Fixture f;
  ASSERT_FALSE(f.net.find("proc")->property("tint")->fromJson({1.0, 0.0, 0.0, 1.0}));
  f.run();
  auto in = f.input();
  auto out = f.canvas->image();
  ASSERT_TRUE(in && out) << f.net.find("proc")->status().toString();
  ASSERT_EQ(out->width(), in->width());
  ASSERT_EQ(out->height(), in->height());
  int bright = 0;
  for (int y = 0; y < in->height(); ++y)
    for (int x = 0; x < in->width(); ++x) {
      const glm::vec4 a = in->color(x, y), b = out->color(x, y);
      EXPECT_FLOAT_EQ(b.r, a.r);  // red kept
      EXPECT_EQ(b.g, 0.0f);       // green and blue removed
      EXPECT_EQ(b.b, 0.0f);
      EXPECT_EQ(b.a, a.a);
      EXPECT_EQ(out->depth(x, y), in->depth(x, y));
      bright += a.r + a.g + a.b > 0.1f;
    }
  EXPECT_GT(bright, 0) << "the slice should show the ball";
}

TEST(@NAME@, AmountZeroLeavesTheImage) {
  Fixture f;
  ASSERT_FALSE(f.net.find("proc")->property("amount")->fromJson(0.0));
  f.run();
  auto in = f.input();
  auto out = f.canvas->image();
  ASSERT_TRUE(in && out);
  for (int y = 0; y < in->height(); ++y)
    for (int x = 0; x < in->width(); ++x) EXPECT_EQ(out->color(x, y), in->color(x, y));
}
