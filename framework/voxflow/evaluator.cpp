#include "voxflow/evaluator.h"

#include <algorithm>
#include <unordered_set>

#include "voxflow/network.h"

namespace voxflow {

std::vector<Processor*> Evaluator::order() const {
  // Depth-first post-order from each sink upstream: a processor is appended
  // after everything it reads from. The network refuses cycles, so a plain
  // visited set suffices. An explicit stack, not recursion: a chain of
  // 50,000 processors must not exhaust the thread's stack.
  std::vector<Processor*> order;
  std::unordered_set<const Processor*> visited;
  struct Frame {
    Processor* processor;
    std::vector<Processor*> upstream;  // producers still to visit
  };
  std::vector<Frame> stack;
  auto push = [&](Processor* p) {
    if (!visited.insert(p).second) return;
    Frame f{p, {}};
    for (auto* in : p->inports())
      for (auto* out : in->connections()) f.upstream.push_back(out->owner());
    std::reverse(f.upstream.begin(), f.upstream.end());  // visited in port order, as before
    stack.push_back(std::move(f));
  };
  for (auto& sink : network_.processors()) {
    if (!sink->isSink()) continue;
    push(sink.get());
    while (!stack.empty()) {
      Frame& top = stack.back();
      if (top.upstream.empty()) {
        order.push_back(top.processor);
        stack.pop_back();
      } else {
        Processor* next = top.upstream.back();
        top.upstream.pop_back();
        push(next);  // may reallocate the stack: `top` is not used after this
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
  for (Processor* p : processors) {
    if (!p->needsRun()) continue;
    const auto before = p->stats().runCount;
    p->run(ctx);
    if (p->stats().runCount != before) report.ran.push_back(p);
  }
  return report;
}

}  // namespace voxflow
