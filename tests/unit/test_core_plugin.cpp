// The GL-free plugin (tests/plugins/volume_threshold_plugin.cpp, linked to
// voxflow::core only) loads at run time, joins a network with the standard
// VolumeSource on the golf-ball phantom, and selects exactly the voxels the
// phantom's geometry puts inside the ball. No GL context exists here.
#include <gtest/gtest.h>

#include <memory>

#include "standard_modules.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "phantoms/golf_ball.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/plugin/processor_registry.h"

using namespace voxflow;

namespace {

// Keeps the last volume it got: the network's sink.
class VolumeSink : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"VolumeSink", "Volume Sink", "Test", "Keeps a volume.", true};
  VolumeSink() : Processor(processorInfo) { addPort(in); }
  VolumeInport in{"volume"};
  std::shared_ptr<const Volume> last;

 protected:
  void process(EvaluationContext&) override { last = in.data(); }
};

std::size_t countOnes(const Volume& v) {
  std::size_t n = 0;
  for (auto b : v.bytes()) n += b == std::byte{1};
  return n;
}

constexpr int kSize = 48;

struct ThresholdNetwork {
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  Network net;
  Processor* source = nullptr;
  Processor* threshold = nullptr;
  VolumeSink* sink = nullptr;
  ThresholdNetwork() {
    registerStandardModules(loader, registryModules);
    loader.load(std::filesystem::path(VOXFLOW_PLUGIN_DIR) / "libvoxflow-volume-threshold-plugin.so", registryModules);
    source = &net.add(registry.create("VolumeSource"), "source");
    threshold = &net.add(registry.create("VolumeThreshold"), "threshold");
    auto s = std::make_unique<VolumeSink>();
    sink = s.get();
    net.add(std::move(s), "sink");
    EXPECT_FALSE(source->property("phantom_size")->fromJson(kSize));
    net.connect("source.volume", "threshold.volume");
    net.connect("threshold.mask", "sink.volume");
  }
  void evaluate() {
    Evaluator evaluator(net);
    EvaluationContext ctx;  // no GL
    evaluator.evaluate(ctx);
  }
};

}  // namespace

TEST(CorePlugin, LoadsAndSaysWhereItCameFrom) {
  ThresholdNetwork t;
  const auto* entry = t.registry.find("VolumeThreshold");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->origin, "volume-threshold");
  EXPECT_EQ(t.threshold->inport("volume")->dataType(), "Volume");
  EXPECT_EQ(t.threshold->outport("mask")->dataType(), "Volume");
}

TEST(CorePlugin, SelectsTheGolfBallOnThePhantom) {
  ThresholdNetwork t;
  t.evaluate();
  ASSERT_TRUE(t.threshold->status().isReady()) << t.threshold->status().toString();
  ASSERT_TRUE(t.sink->last);
  const Volume& mask = *t.sink->last;
  EXPECT_EQ(mask.dimensions(), glm::ivec3(kSize));
  EXPECT_EQ(mask.voxelType(), VoxelType::UInt8);

  // What the geometry says: voxel centres inside the dimpled ball at step 0.
  const GolfBallGeometry ball;
  std::size_t inside = 0, selectedInside = 0;
  for (int z = 0; z < kSize; ++z)
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::vec3 model = (glm::vec3(x, y, z) + 0.5f) / float(kSize);
        const bool in = ball.signedDistance(model, 0) < 0.0f;
        inside += in;
        const std::size_t i = (std::size_t(z) * kSize + y) * kSize + x;
        selectedInside += in && mask.bytes()[i] == std::byte{1};
      }
  const std::size_t selected = countOnes(mask);
  ASSERT_GT(inside, 1000u);
  // Half the intensity is the partial-volume edge's middle: the mask is the
  // ball up to voxels on its surface (a 48^3 grid's surface layer is ~13%
  // of the ball's voxels; allow a third of that either way).
  EXPECT_NEAR(double(selected), double(inside), 0.045 * double(inside));
  EXPECT_GE(double(selectedInside), 0.95 * double(inside));
}

TEST(CorePlugin, PropertiesChangeTheResult) {
  ThresholdNetwork t;
  t.evaluate();
  const std::size_t above = countOnes(*t.sink->last);
  ASSERT_FALSE(t.threshold->property("invert")->fromJson(true));
  t.evaluate();
  EXPECT_EQ(countOnes(*t.sink->last), t.sink->last->voxelCount() - above);
  // Everything but the empty background is above 0; nothing is above 1.
  ASSERT_FALSE(t.threshold->property("invert")->fromJson(false));
  ASSERT_FALSE(t.threshold->property("threshold")->fromJson(1.0));
  t.evaluate();
  EXPECT_EQ(countOnes(*t.sink->last), 0u);
}
