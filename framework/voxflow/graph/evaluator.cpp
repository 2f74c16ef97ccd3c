#include "voxflow/graph/evaluator.h"

#include <unordered_set>
#include <utility>

#include "voxflow/graph/network.h"

namespace voxflow {

std::vector<Processor*> Evaluator::order() const {
  // Depth-first post-order from each sink upstream: a processor is appended
  // after everything it reads from. The network refuses cycles, so a plain
  // visited set suffices. An explicit stack, not recursion: a chain of
  // 50,000 processors must not exhaust the thread's stack. An entry
  // {p, true} appends p once the producers pushed above it are done.
  std::vector<Processor*> order;
  std::unordered_set<const Processor*> visited;
  std::vector<std::pair<Processor*, bool>> stack;
  for (auto& sink : network_.processors()) {
    if (!sink->isSink()) continue;
    stack.emplace_back(sink.get(), false);
    while (!stack.empty()) {
      const auto [p, producersDone] = stack.back();
      stack.pop_back();
      if (producersDone) {
        order.push_back(p);
        continue;
      }
      if (!visited.insert(p).second) continue;
      stack.emplace_back(p, true);
      // Reversed, so that producers are visited in port order.
      const auto& inports = p->inports();
      for (auto in = inports.rbegin(); in != inports.rend(); ++in) {
        const auto& producers = (*in)->connections();
        for (auto out = producers.rbegin(); out != producers.rend(); ++out) stack.emplace_back((*out)->owner(), false);
      }
    }
  }
  return order;
}

void Evaluator::propagateSizes(const std::vector<Processor*>& order) {
  // Consumers first, so each outport sees its consumers' final requests.
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    Processor* p = *it;
    for (auto* out : p->outports()) {
      glm::ivec2 size(0);
      for (auto* in : out->connections()) size = glm::max(size, in->requestedSize());
      if (size != out->requestedSize_) {
        out->requestedSize_ = size;
        p->invalidate(InvalidationLevel::InvalidOutput);
      }
    }
    p->updateRequestedSizes();
  }
}

EvaluationReport Evaluator::evaluate(EvaluationContext& ctx) {
  ++evaluations_;
  EvaluationReport report;
  const auto processors = order();
  propagateSizes(processors);
  for (Processor* p : processors) p->updateDerived();
  // Processors that wait for the next evaluation: unfinished work, not
  // started (deadline), or downstream of either.
  std::unordered_set<const Processor*> waiting;
  auto upstreamWaits = [&](const Processor* p) {
    for (auto* in : p->inports())
      for (auto* out : in->connections())
        if (waiting.count(out->owner())) return true;
    return false;
  };
  for (Processor* p : processors) {
    const bool mustWait = !waiting.empty() && upstreamWaits(p);
    if (mustWait || (p->needsRun() && !report.ran.empty() && ctx.pastDeadline())) {
      waiting.insert(p);
      report.complete = false;
      continue;
    }
    if (!p->needsRun()) continue;
    const auto before = p->stats().runCount;
    p->run(ctx);
    if (p->stats().runCount != before) report.ran.push_back(p);
    if (p->hasUnfinishedWork()) {
      waiting.insert(p);
      report.unfinished.push_back(p);
      report.complete = false;
    }
  }
  return report;
}

}  // namespace voxflow
