// Work split across evaluations (EvaluationContext::deadline,
// Processor::continueLater): what waits, what goes on, what starts over,
// cancel, composites, and the VolumeSource's read on a thread.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "medical_io/medical_readers.h"
#include "test_processors.h"
#include "geometry/iso_surface_extractor/iso_surface_extractor.h"
#include "volume/volume_source/volume_source.h"
#include "voxflow/composite/composite.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "phantoms/phantom.h"

using namespace voxflow;
using namespace voxflow::test;

namespace {

// Emits value x 10 after `parts` runs under a deadline (one part per run),
// at once without one. Counts how often it began the work afresh.
class SlowNumber : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"SlowNumber", "Slow Number", "Test", "A number in parts."};
  SlowNumber() : Processor(processorInfo) {
    addPort(out);
    addProperty(value);
  }
  DataOutport<Number> out{"value"};
  IntProperty value{"value", "Value", 1, -100, 100};
  int parts = 4;
  int done = 0, starts = 0, dropped = 0;

 protected:
  void process(EvaluationContext& ctx) override {
    if (!continuesUnfinishedWork()) {
      done = 0;
      ++starts;
    }
    if (ctx.deadline && ++done < parts) {
      continueLater(static_cast<float>(done) / parts, "part " + std::to_string(done));
      return;
    }
    out.setData(std::make_shared<Number>(Number{value.get() * 10.0}));
  }
  void dropUnfinishedWork() override { ++dropped; }
};

EvaluationContext pastDeadline() {
  EvaluationContext ctx;
  ctx.deadline = std::chrono::steady_clock::now();  // already past: one processor per evaluation
  return ctx;
}

// slow -> add -> sink, with a plain source on add's other inport.
struct Pipeline {
  Network net;
  SlowNumber& slow = static_cast<SlowNumber&>(net.add(std::make_unique<SlowNumber>(), "slow"));
  NumberSource& plain = static_cast<NumberSource&>(net.add(std::make_unique<NumberSource>(), "plain"));
  AddNumbers& add = static_cast<AddNumbers&>(net.add(std::make_unique<AddNumbers>(), "add"));
  NumberSink& sink = static_cast<NumberSink&>(net.add(std::make_unique<NumberSink>(), "sink"));
  Evaluator evaluator{net};
  Pipeline() {
    net.connect("slow.value", "add.a");
    net.connect("plain.value", "add.b");
    net.connect("add.sum", "sink.in");
  }
};

}  // namespace

TEST(SplitWork, WithoutADeadlineEverythingFinishesInOneEvaluation) {
  Pipeline p;
  EvaluationContext ctx;
  const auto report = p.evaluator.evaluate(ctx);
  EXPECT_TRUE(report.complete);
  EXPECT_TRUE(report.unfinished.empty());
  EXPECT_DOUBLE_EQ(p.sink.last, 11.0);
  EXPECT_EQ(p.slow.starts, 1);
}

TEST(SplitWork, UnfinishedWorkGoesOnAndWhatIsDownstreamWaitsForIt) {
  Pipeline p;
  EvaluationContext ctx = pastDeadline();
  // Evaluation 1: slow does part 1 and nothing else starts (the deadline has passed).
  auto r = p.evaluator.evaluate(ctx);
  EXPECT_FALSE(r.complete);
  ASSERT_EQ(r.ran.size(), 1u);
  EXPECT_EQ(r.ran[0], &p.slow);
  EXPECT_TRUE(p.slow.hasUnfinishedWork());
  EXPECT_TRUE(p.slow.status().isWorking());
  EXPECT_FLOAT_EQ(p.slow.status().fraction(), 0.25f);
  EXPECT_EQ(p.slow.status().toString(), "working: 25% part 1");
  EXPECT_FALSE(p.slow.out.hasData());
  // Evaluations 2 and 3: slow goes on (not afresh) and uses the time; the
  // rest waits (plain because the deadline has passed, add and sink for slow).
  for (int i = 0; i < 2; ++i) r = p.evaluator.evaluate(ctx);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(p.slow.starts, 1);
  EXPECT_EQ(p.plain.stats().runCount, 0u);
  EXPECT_EQ(p.add.stats().runCount, 0u);
  EXPECT_EQ(p.sink.stats().runCount, 0u);
  // Evaluation 4 finishes slow; add and sink follow, one per evaluation.
  int evaluations = 0;
  do {
    r = p.evaluator.evaluate(ctx);
  } while (!r.complete && ++evaluations < 10);
  EXPECT_TRUE(r.complete);
  EXPECT_DOUBLE_EQ(p.sink.last, 11.0);
  EXPECT_EQ(p.sink.stats().runCount, 1u);  // once, with the finished input
  EXPECT_EQ(p.add.stats().runCount, 1u);
  EXPECT_EQ(p.slow.starts, 1);
  EXPECT_TRUE(p.slow.status().isReady());
  EXPECT_TRUE(p.evaluator.evaluate(ctx).ran.empty());
}

TEST(SplitWork, AChangeWhileWorkingStartsTheWorkOverWithTheNewValue) {
  Pipeline p;
  EvaluationContext ctx = pastDeadline();
  p.evaluator.evaluate(ctx);
  p.evaluator.evaluate(ctx);
  EXPECT_EQ(p.slow.done, 2);
  p.slow.value.set(3);  // a newer change supersedes the work under way
  p.evaluator.evaluate(ctx);
  EXPECT_EQ(p.slow.starts, 2);
  EXPECT_EQ(p.slow.done, 1);
  for (int i = 0; i < 20 && !p.evaluator.evaluate(ctx).complete; ++i) {
  }
  EXPECT_DOUBLE_EQ(p.sink.last, 31.0);
  EXPECT_EQ(p.sink.stats().runCount, 1u);
}

TEST(SplitWork, CancelKeepsTheOldOutputShowsCancelledAndAChangeRunsAgain) {
  Pipeline p;
  EvaluationContext full;
  p.evaluator.evaluate(full);
  EXPECT_DOUBLE_EQ(p.sink.last, 11.0);
  EvaluationContext ctx = pastDeadline();
  p.slow.value.set(2);
  p.evaluator.evaluate(ctx);
  ASSERT_TRUE(p.slow.hasUnfinishedWork());
  EXPECT_FALSE(p.plain.cancel());  // nothing to cancel there
  EXPECT_TRUE(p.slow.cancel());
  EXPECT_EQ(p.slow.dropped, 1);
  EXPECT_FALSE(p.slow.hasUnfinishedWork());
  EXPECT_TRUE(p.slow.status().isError());
  EXPECT_NE(p.slow.status().reason().find("cancelled"), std::string::npos);
  ASSERT_TRUE(p.slow.out.hasData());
  EXPECT_DOUBLE_EQ(p.slow.out.data()->value, 10.0);  // the old result stays
  EXPECT_TRUE(p.evaluator.evaluate(ctx).complete);  // not retried by itself
  EXPECT_EQ(p.slow.starts, 2);
  p.slow.value.set(4);
  for (int i = 0; i < 20 && !p.evaluator.evaluate(ctx).complete; ++i) {
  }
  EXPECT_DOUBLE_EQ(p.sink.last, 41.0);
  EXPECT_TRUE(p.slow.status().isReady());
}

TEST(SplitWork, ACompositeIsUnfinishedWhileItsInsideIs) {
  Network net;
  auto& composite = static_cast<Composite&>(net.add(std::make_unique<Composite>(), "group"));
  auto& slow = static_cast<SlowNumber&>(composite.inner().add(std::make_unique<SlowNumber>(), "slow"));
  composite.exposeOutport("value", "slow.value");
  auto& sink = static_cast<NumberSink&>(net.add(std::make_unique<NumberSink>(), "sink"));
  net.connect("group.value", "sink.in");
  Evaluator evaluator(net);
  EvaluationContext ctx = pastDeadline();
  auto r = evaluator.evaluate(ctx);
  EXPECT_FALSE(r.complete);
  EXPECT_TRUE(composite.hasUnfinishedWork());
  EXPECT_TRUE(composite.status().isWorking()) << composite.status().toString();
  for (int i = 0; i < 20 && !r.complete; ++i) r = evaluator.evaluate(ctx);
  EXPECT_TRUE(r.complete);
  EXPECT_DOUBLE_EQ(sink.last, 10.0);
  EXPECT_EQ(slow.starts, 1);
  EXPECT_EQ(sink.stats().runCount, 1u);
}

TEST(SplitWork, CancellingACompositeCancelsItsInside) {
  Network net;
  auto& composite = static_cast<Composite&>(net.add(std::make_unique<Composite>(), "group"));
  auto& slow = static_cast<SlowNumber&>(composite.inner().add(std::make_unique<SlowNumber>(), "slow"));
  composite.exposeOutport("value", "slow.value");
  net.add(std::make_unique<NumberSink>(), "sink");
  net.connect("group.value", "sink.in");
  Evaluator evaluator(net);
  EvaluationContext ctx = pastDeadline();
  evaluator.evaluate(ctx);
  ASSERT_TRUE(slow.hasUnfinishedWork());
  EXPECT_TRUE(composite.cancel());
  EXPECT_FALSE(slow.hasUnfinishedWork());
  EXPECT_EQ(slow.dropped, 1);
}

// ---------------------------------------------------------------- VolumeSource

namespace {

struct Source {
  VolumeReaderRegistry readers = medicalVolumeReaders();  // as the application's modules give them
  Network net;
  VolumeSource& source = static_cast<VolumeSource&>(net.add(std::make_unique<VolumeSource>(&readers), "source"));
  Source() {
    // Run directly (Processor::run), as an evaluator would: the source is no sink.
    source.property("source")->fromJson("phantom");
    source.property("phantom")->fromJson("heart");
    source.property("phantom_size")->fromJson(48);
  }
  const Outport& volume() { return *source.outport("volume"); }
};

// Runs the source under a past deadline until it is done (polling its thread).
int runUntilDone(Processor& p, EvaluationContext& ctx) {
  int runs = 0;
  do {
    p.run(ctx);
    ++runs;
    if (p.hasUnfinishedWork()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  } while (p.hasUnfinishedWork() && runs < 5000);
  return runs;
}

}  // namespace

TEST(SplitWork, AVolumeSourceReadsOnAThreadUnderADeadlineAndGivesTheSameVolume) {
  Source s;
  EvaluationContext ctx = pastDeadline();
  s.source.run(ctx);
  EXPECT_TRUE(s.source.hasUnfinishedWork());
  EXPECT_TRUE(s.source.status().isWorking());
  EXPECT_NE(s.source.status().reason().find("heart"), std::string::npos) << s.source.status().toString();
  EXPECT_FALSE(s.volume().hasData());
  EXPECT_GT(runUntilDone(s.source, ctx), 0);
  ASSERT_TRUE(s.source.status().isReady()) << s.source.status().toString();
  EXPECT_EQ(s.source.loadCount(), 1);
  auto threaded = std::static_pointer_cast<const Volume>(s.volume().anyData());
  ASSERT_TRUE(threaded);
  const auto direct = makePhantom(Phantom::Heart, 48).step(0);
  ASSERT_EQ(threaded->dimensions(), direct->dimensions());
  for (int z = 0; z < 48; z += 7)
    for (int y = 0; y < 48; y += 5)
      for (int x = 0; x < 48; x += 3) ASSERT_EQ(threaded->normalizedAt(x, y, z), direct->normalizedAt(x, y, z));
}

TEST(SplitWork, ANewChoiceWhileAVolumeSourceReadsSupersedesTheRead) {
  Source s;
  EvaluationContext ctx = pastDeadline();
  s.source.run(ctx);  // begins reading the 48^3 heart
  s.source.property("phantom_size")->fromJson(32);
  runUntilDone(s.source, ctx);
  ASSERT_TRUE(s.source.status().isReady()) << s.source.status().toString();
  auto v = std::static_pointer_cast<const Volume>(s.volume().anyData());
  ASSERT_TRUE(v);
  EXPECT_EQ(v->dimensions(), glm::ivec3(32));
  EXPECT_EQ(s.source.loadCount(), 1);  // the superseded read never became the output
}

TEST(SplitWork, CancellingAVolumeSourceStopsTheReadAndKeepsThePreviousVolume) {
  Source s;
  EvaluationContext full;
  s.source.run(full);
  ASSERT_TRUE(s.volume().hasData());
  const auto before = s.volume().anyData();
  EvaluationContext ctx = pastDeadline();
  s.source.property("phantom_size")->fromJson(64);
  s.source.run(ctx);
  ASSERT_TRUE(s.source.hasUnfinishedWork());
  EXPECT_TRUE(s.source.cancel());  // joins the reading thread
  EXPECT_TRUE(s.source.status().isError());
  EXPECT_EQ(s.volume().anyData(), before);
  EXPECT_EQ(s.source.loadCount(), 1);
  // Choosing again reads again.
  s.source.property("phantom_size")->fromJson(40);
  runUntilDone(s.source, ctx);
  ASSERT_TRUE(s.source.status().isReady()) << s.source.status().toString();
  EXPECT_EQ(std::static_pointer_cast<const Volume>(s.volume().anyData())->dimensions(), glm::ivec3(40));
}

TEST(SplitWork, AFailedReadOnTheThreadIsTheProcessorsError) {
  Source s;
  s.source.property("source")->fromJson("file");
  s.source.property("file")->fromJson("/nonexistent/volume.nii");
  EvaluationContext ctx = pastDeadline();
  runUntilDone(s.source, ctx);
  EXPECT_TRUE(s.source.status().isError());
  EXPECT_NE(s.source.status().reason().find("volume.nii"), std::string::npos) << s.source.status().toString();
  EXPECT_FALSE(s.volume().hasData());
}

// ---------------------------------------------------------------- IsoSurfaceExtractor

namespace {

struct Extraction {
  Network net;
  VolumeSource& source = static_cast<VolumeSource&>(net.add(std::make_unique<VolumeSource>(), "source"));
  IsoSurfaceExtractor& iso = static_cast<IsoSurfaceExtractor&>(net.add(std::make_unique<IsoSurfaceExtractor>(), "iso"));
  Extraction() {
    source.property("phantom")->fromJson("heart");
    source.property("phantom_size")->fromJson(64);
    net.connect("source.volume", "iso.volume");
    EvaluationContext full;
    source.run(full);
  }
  std::shared_ptr<const Mesh> mesh() { return std::static_pointer_cast<const Mesh>(iso.outport("mesh")->anyData()); }
};

}  // namespace

TEST(SplitWork, AnIsoSurfaceIsExtractedOnAThreadUnderADeadlineWithTheSameMesh) {
  Extraction a, b;
  EvaluationContext full;
  a.iso.run(full);
  ASSERT_TRUE(a.mesh());
  EvaluationContext ctx = pastDeadline();
  b.iso.run(ctx);
  EXPECT_TRUE(b.iso.status().isWorking()) << b.iso.status().toString();
  EXPECT_FALSE(b.mesh());
  runUntilDone(b.iso, ctx);
  ASSERT_TRUE(b.iso.status().isReady()) << b.iso.status().toString();
  ASSERT_TRUE(b.mesh());
  const auto& pa = a.mesh()->parts().at(0);
  const auto& pb = b.mesh()->parts().at(0);
  EXPECT_GT(pa.triangleCount(), 1000u);
  EXPECT_EQ(pa.positions, pb.positions);
  EXPECT_EQ(pa.indices, pb.indices);
  EXPECT_EQ(b.iso.extractionCount(), 1);
}

TEST(SplitWork, ANewIsoValueWhileExtractingSupersedesTheExtraction) {
  Extraction a, b;
  a.iso.property("iso_value")->fromJson(0.3);
  EvaluationContext full;
  a.iso.run(full);
  EvaluationContext ctx = pastDeadline();
  b.iso.run(ctx);  // begins at 0.5
  b.iso.property("iso_value")->fromJson(0.3);
  runUntilDone(b.iso, ctx);
  ASSERT_TRUE(b.mesh());
  EXPECT_EQ(b.mesh()->parts().at(0).indices, a.mesh()->parts().at(0).indices);
  EXPECT_EQ(b.iso.extractionCount(), 1);
  b.iso.property("iso_value")->fromJson(0.6);
  b.iso.run(ctx);
  EXPECT_TRUE(b.iso.cancel());  // stops the thread at its next slice
  EXPECT_TRUE(b.iso.status().isError());
  EXPECT_EQ(b.mesh()->parts().at(0).indices, a.mesh()->parts().at(0).indices);  // the previous mesh stays
}

TEST(SplitWork, AnEvaluationWithoutADeadlineFinishesAReadUnderWay) {
  // An export in the editor evaluates without a deadline while a read may be
  // under way on its thread: it waits for it instead of leaving it unfinished.
  Source s;
  EvaluationContext ctx = pastDeadline();
  s.source.run(ctx);
  ASSERT_TRUE(s.source.hasUnfinishedWork());
  EvaluationContext full;
  s.source.run(full);
  EXPECT_FALSE(s.source.hasUnfinishedWork());
  ASSERT_TRUE(s.source.status().isReady()) << s.source.status().toString();
  EXPECT_EQ(std::static_pointer_cast<const Volume>(s.volume().anyData())->dimensions(), glm::ivec3(48));
  EXPECT_EQ(s.source.loadCount(), 1);
}
