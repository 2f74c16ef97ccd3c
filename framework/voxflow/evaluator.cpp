#include "voxflow/evaluator.h"

#include <unordered_set>

#include "voxflow/network.h"

namespace voxflow {

std::vector<Processor*> Evaluator::order() const {
  // Depth-first post-order from each sink upstream: a processor is appended
  // after everything it reads from. The network refuses cycles, so a plain
  // visited set suffices.
  std::vector<Processor*> order;
  std::unordered_set<const Processor*> visited;
  auto visit = [&](auto&& self, Processor* p) -> void {
    if (!visited.insert(p).second) return;
    for (auto* in : p->inports())
      for (auto* out : in->connections()) self(self, out->owner());
    order.push_back(p);
  };
  for (auto& p : network_.processors())
    if (p->isSink()) visit(visit, p.get());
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
