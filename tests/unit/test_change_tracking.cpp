// Change tracking: a property knows whether it changed since its processor
// last ran, an inport whether its data changed, and a consumer re-runs only
// when what it reads changed, so an outport whose data stays the same
// object re-runs nobody.
#include <gtest/gtest.h>

#include "base/canvas/canvas.h"
#include "test_processors.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/ports/volume_sequence_port.h"
#include "volume/volume_source/volume_source.h"

using namespace voxflow;
using namespace voxflow::test;

namespace {

// A sink that counts what it gets, on a port of type T.
template <class T>
class Counter : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"TestCounter", "Counter", "Test", "Counts.", true};
  Counter() : Processor(processorInfo) { addPort(in); }
  DataInport<T> in{"in"};
  bool changedAtRun = false;

 protected:
  void process(EvaluationContext&) override { changedAtRun = in.hasChanged(); }
};

}  // namespace

TEST(ChangeTracking, APropertyIsModifiedUntilItsProcessorHasRun) {
  Network net;
  auto& src = static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "src"));
  auto& sink = static_cast<NumberSink&>(net.add(std::make_unique<NumberSink>(), "sink"));
  net.connect("src.value", "sink.in");
  EXPECT_TRUE(src.value.isModified());  // nothing has run yet
  Evaluator ev(net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  EXPECT_FALSE(src.value.isModified());
  EXPECT_TRUE(src.modifiedProperties().empty());
  src.value.set(7);
  src.value.set(7);  // the same value again is no change
  ASSERT_EQ(src.modifiedProperties(), std::vector<Property*>{&src.value});
  EXPECT_FALSE(src.mode.isModified());
  ev.evaluate(ctx);
  EXPECT_FALSE(src.value.isModified());
  // A failed run did not do the work the change asked for: still modified.
  src.fail.set(true);
  src.value.set(8);
  ev.evaluate(ctx);
  EXPECT_TRUE(src.status().isError());
  EXPECT_TRUE(src.value.isModified());
}

TEST(ChangeTracking, AnInportKnowsWhetherItsDataChanged) {
  Network net;
  auto& src = static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "src"));
  auto& sink = static_cast<NumberSink&>(net.add(std::make_unique<NumberSink>(), "sink"));
  net.connect("src.value", "sink.in");
  Evaluator ev(net);
  EvaluationContext ctx;
  EXPECT_TRUE(sink.inports()[0]->hasChanged());
  ev.evaluate(ctx);
  EXPECT_FALSE(sink.inports()[0]->hasChanged());
  src.value.set(3);
  EXPECT_FALSE(sink.inports()[0]->hasChanged());  // the producer has not run yet
  EXPECT_TRUE(sink.isValid());                   // nothing downstream is touched
  EXPECT_TRUE(sink.needsRun() == false);
  ev.evaluate(ctx);
  EXPECT_EQ(sink.stats().runCount, 2u);
  EXPECT_DOUBLE_EQ(sink.last, 3.0);
  // Setting the object the outport already holds is no change.
  const std::uint64_t version = src.outports()[0]->version();
  src.outports()[0]->setAnyData(src.outports()[0]->anyData());
  EXPECT_EQ(src.outports()[0]->version(), version);
  EXPECT_FALSE(sink.needsRun());
}

TEST(ChangeTracking, ChangingTheStepOfAVolumeSourceDoesNotReRunConsumersOfItsUnchangedSequence) {
  Network net;
  auto& source = static_cast<VolumeSource&>(net.add(std::make_unique<VolumeSource>(), "source"));
  ASSERT_FALSE(source.property("phantom")->fromJson("golfball"));
  ASSERT_FALSE(source.property("phantom_size")->fromJson(16));
  auto& onSequence = static_cast<Counter<VolumeSequence>&>(net.add(std::make_unique<Counter<VolumeSequence>>(), "seq"));
  auto& onVolume = static_cast<Counter<Volume>&>(net.add(std::make_unique<Counter<Volume>>(), "vol"));
  net.connect("source.sequence", "seq.in");
  net.connect("source.volume", "vol.in");
  Evaluator ev(net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  ASSERT_EQ(onSequence.stats().runCount, 1u);
  ASSERT_EQ(onVolume.stats().runCount, 1u);
  for (int step = 1; step < 5; ++step) {
    ASSERT_FALSE(source.property("timestep")->fromJson(step));
    const auto report = ev.evaluate(ctx);
    EXPECT_EQ(report.ran, (std::vector<Processor*>{&source, &onVolume})) << step;
  }
  EXPECT_EQ(onSequence.stats().runCount, 1u);
  EXPECT_EQ(onVolume.stats().runCount, 5u);
  EXPECT_TRUE(onVolume.changedAtRun);
  // A new phantom is a new sequence: both consumers re-run.
  ASSERT_FALSE(source.property("phantom_size")->fromJson(20));
  ev.evaluate(ctx);
  EXPECT_EQ(onSequence.stats().runCount, 2u);
  EXPECT_EQ(onVolume.stats().runCount, 6u);
}

TEST(ChangeTracking, ConnectingOrDisconnectingIsAChangeOfTheInport) {
  Network net;
  net.add(std::make_unique<NumberSource>(), "a");
  net.add(std::make_unique<NumberSource>(), "b");
  auto& sink = static_cast<NumberSink&>(net.add(std::make_unique<NumberSink>(), "sink"));
  static_cast<NumberSource*>(net.find("b"))->value.set(9);
  net.connect("a.value", "sink.in");
  Evaluator ev(net);
  EvaluationContext ctx;
  ev.evaluate(ctx);
  EXPECT_DOUBLE_EQ(sink.last, 1.0);
  net.connect("b.value", "sink.in");  // replaces a: b has data already
  ev.evaluate(ctx);
  EXPECT_DOUBLE_EQ(sink.last, 9.0);
  EXPECT_EQ(sink.stats().runCount, 2u);
}
