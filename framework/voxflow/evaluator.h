#pragma once
// Runs what the sinks need, and only what changed.
//
// The order is built backwards from the sinks (canvases, writers): every
// processor some sink depends on, sorted so that producers come before their
// consumers. A processor with no sink downstream is never run. A valid
// processor is skipped and its outports keep their cached data. Each run is
// counted and timed on the processor (Processor::stats), so tests and the
// editor can see exactly what ran.
#include <cstdint>
#include <vector>

#include "voxflow/evaluation_context.h"

namespace voxflow {

class Network;
class Processor;

struct EvaluationReport {
  std::vector<Processor*> ran;  // in the order they ran
};

class Evaluator {
 public:
  explicit Evaluator(Network& network) : network_(network) {}

  // The processors the sinks depend on, producers first.
  std::vector<Processor*> order() const;
  EvaluationReport evaluate(EvaluationContext& ctx);
  std::uint64_t evaluationCount() const { return evaluations_; }

 private:
  void propagateSizes(const std::vector<Processor*>& order);
  Network& network_;
  std::uint64_t evaluations_ = 0;
};

}  // namespace voxflow
