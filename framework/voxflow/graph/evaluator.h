#pragma once
// Runs what the sinks need, and only what changed.
//
// The order is built backwards from the sinks (canvases, writers): every
// processor some sink depends on, sorted so that producers come before their
// consumers. A processor with no sink downstream is never run. An evaluation
// has three stages:
//   1. sizes:   requested render sizes travel from the sinks upstream
//               (Processor::updateRequestedSizes), consumers first;
//   2. derived: each processor computes its derived properties
//               (Processor::updateDerived), producers first, so a derived
//               value reaches the processors its links lead to (never
//               upstream ones: Network::addLink refuses that) before they run;
//   3. run:     producers first, every processor that is invalid or whose
//               inports read changed data (Processor::needsRun). A valid
//               processor with unchanged inputs is skipped and its outports
//               keep their cached data.
// Each run is counted and timed on the processor (Processor::stats), so
// tests and the editor can see exactly what ran.
//
// With a deadline (EvaluationContext::deadline, the editor's frame budget)
// an evaluation may end unfinished: a processor that split its work
// (Processor::continueLater) and everything downstream of it wait for the
// next evaluation, so a consumer never mixes a new input with an old one;
// once the deadline has passed no further processor starts (at least one
// runs per evaluation, so work always advances). Without a deadline every
// evaluation is complete.
#include <cstdint>
#include <vector>

#include "voxflow/graph/evaluation_context.h"

namespace voxflow {

class Network;
class Processor;

struct EvaluationReport {
  std::vector<Processor*> ran;  // in the order they ran
  // Everything the sinks need is up to date. False: some processors wait
  // for the next evaluation (`unfinished` has those with work under way).
  bool complete = true;
  std::vector<Processor*> unfinished;
};

class Evaluator {
 public:
  explicit Evaluator(Network& network) : network_(network) {}

  // The processors the sinks depend on, producers first.
  std::vector<Processor*> order() const;
  EvaluationReport evaluate(EvaluationContext& ctx);
  std::uint64_t evaluationCount() const { return evaluations_; }
  // Stage 1 alone, for a composite that must know what its inside asks of
  // its inports before its own network runs.
  void propagateSizes() { propagateSizes(order()); }

 private:
  void propagateSizes(const std::vector<Processor*>& order);
  Network& network_;
  std::uint64_t evaluations_ = 0;
};

}  // namespace voxflow
