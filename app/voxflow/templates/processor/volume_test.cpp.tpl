// Runs @NAME@ on the golf-ball phantom through a real network:
// VolumeSource -> @NAME@ -> a sink, loaded from the built plugin file.
#include <gtest/gtest.h>

#include "standard_modules.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/plugin/processor_registry.h"

using namespace voxflow;

namespace {

class VolumeSink : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"VolumeSink", "Volume Sink", "Test", "Keeps a volume.", true};
  VolumeSink() : Processor(processorInfo) { addPort(in); }
  VolumeInport in{"volume"};
  std::shared_ptr<const Volume> last;

 protected:
  void process(EvaluationContext&) override { last = in.data(); }
};

struct Fixture {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  Network net;
  VolumeSink* sink = nullptr;
  Fixture() {
    registerStandardModules(loader, registryModules);
    loader.load(PLUGIN_FILE, registryModules);
    net.add(registry.create("VolumeSource"), "source");
    net.add(registry.create("@NAME@"), "proc");
    auto s = std::make_unique<VolumeSink>();
    sink = s.get();
    net.add(std::move(s), "sink");
    EXPECT_FALSE(net.find("source")->property("phantom_size")->fromJson(32));
    net.connect("source.volume", "proc.volume");
    net.connect("proc.volume", "sink.volume");
  }
  std::shared_ptr<const Volume> run() {
    Evaluator evaluator(net);
    EvaluationContext ctx;  // no GL needed
    evaluator.evaluate(ctx);
    return sink->last;
  }
  std::shared_ptr<const Volume> input() const {
    return static_cast<const VolumeOutport*>(net.find("source")->outport("volume"))->data();
  }
};

}  // namespace

TEST(@NAME@, WindowsTheGolfBall) {
  Fixture f;
  auto out = f.run();
  ASSERT_TRUE(out) << f.net.find("proc")->status().toString();
  auto in = f.input();
  ASSERT_EQ(out->dimensions(), in->dimensions());
  const glm::ivec3 d = in->dimensions();
  int background = 0, inside = 0, aboveHalf = 0, inputAboveMiddle = 0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        const float n = in->normalizedAt(x, y, z), v = out->normalizedAt(x, y, z);
        if (n == 0.0f) {  // empty space stays empty
          EXPECT_EQ(v, 0.0f);
          ++background;
        }
        if (n >= 0.75f) {  // the ball's inside is above the window
          EXPECT_EQ(v, 1.0f);
          ++inside;
        }
        aboveHalf += v > 0.5f;
        inputAboveMiddle += n > 0.5f;
      }
  EXPECT_GT(background, 0);
  EXPECT_GT(inside, 0);
  // The window's middle (0.5 = (low + high) / 2) maps to 0.5.
  EXPECT_EQ(aboveHalf, inputAboveMiddle);
}

TEST(@NAME@, APropertyChangeReRunsIt) {
  Fixture f;
  auto first = f.run();
  ASSERT_FALSE(f.net.find("proc")->property("low")->fromJson(0.9));
  ASSERT_FALSE(f.net.find("proc")->property("high")->fromJson(1.0));
  auto second = f.run();
  ASSERT_TRUE(first && second);
  EXPECT_NE(first, second);
  double sumFirst = 0, sumSecond = 0;
  const glm::ivec3 d = first->dimensions();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        sumFirst += first->normalizedAt(x, y, z);
        sumSecond += second->normalizedAt(x, y, z);
      }
  EXPECT_LT(sumSecond, sumFirst);  // a higher window selects less
}
