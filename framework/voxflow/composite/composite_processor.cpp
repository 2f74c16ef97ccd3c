#include "voxflow/composite/composite_processor.h"

#include <algorithm>
#include <stdexcept>

namespace voxflow {
namespace {

// Inside a composite: holds what the composite's inport received.
class CompositeInput : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"CompositeInput", "Composite input", "Internal",
                                                  "The data the composite received on one of its inports."};
  CompositeInput(const std::string& type, glm::vec3 color) : Processor(processorInfo), out("data", type, color) {
    addPort(out);
  }
  GenericOutport out;

 protected:
  void process(EvaluationContext&) override {}  // the composite sets `out`
};

// Inside a composite: a sink for one of its outports; asks for its size.
class CompositeOutput : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"CompositeOutput", "Composite output", "Internal",
                                                  "What the composite publishes on one of its outports.", true};
  CompositeOutput(const std::string& type, glm::vec3 color) : Processor(processorInfo), in("data", type, color) {
    addPort(in);
  }
  void updateRequestedSizes() override { in.setRequestedSize(size); }
  GenericInport in;
  glm::ivec2 size{0};

 protected:
  void process(EvaluationContext&) override {}
};

std::string inputId(const std::string& name) { return "in-" + name; }
std::string outputId(const std::string& name) { return "out-" + name; }

}  // namespace

CompositeProcessor::CompositeProcessor(const ProcessorInfo& info)
    : Processor(info), inner_(std::make_unique<Network>()), evaluator_(std::make_unique<Evaluator>(*inner_)) {
  inner_->setOwner(this);
}

// The inside may hold GL objects: destroyed here, while the application's
// context is still current (as for any processor).
CompositeProcessor::~CompositeProcessor() = default;

std::vector<std::string> CompositeProcessor::exposedPropertyPaths() const {
  std::vector<std::string> out;
  for (const auto& [path, p] : exposedProperties_) out.push_back(path);
  return out;
}

Inport& CompositeProcessor::exposeInport(const std::string& name, const std::vector<std::string>& targets,
                                         std::string description) {
  if (targets.empty()) throw NetworkError(info().type + ": inport '" + name + "' feeds no inner inport");
  Inport* first = inner_->findInport(targets.front());
  if (!first) throw NetworkError(info().type + ": no inner inport '" + targets.front() + "'");
  if (inport(name)) throw NetworkError(info().type + ": two inports named '" + name + "'");
  auto& relay = static_cast<CompositeInput&>(inner_->add(
      std::make_unique<CompositeInput>(std::string(first->dataType()), first->dataColor()), inputId(name)));
  (void)relay;
  outerInports_.push_back(std::make_unique<GenericInport>(
      name, std::string(first->dataType()), first->dataColor(),
      description.empty() ? first->description() : std::move(description), first->isOptional()));
  addPort(*outerInports_.back());
  exposedInports_.push_back({outerInports_.back().get(), {}});
  retargetInport(name, targets);
  return *outerInports_.back();
}

void CompositeProcessor::retargetInport(const std::string& name, const std::vector<std::string>& targets) {
  auto it = std::find_if(exposedInports_.begin(), exposedInports_.end(),
                         [&](const ExposedInport& e) { return e.outer->name() == name; });
  if (it == exposedInports_.end()) throw NetworkError(info().type + ": no exposed inport '" + name + "'");
  auto* relay = static_cast<CompositeInput*>(inner_->find(inputId(name)));
  for (Inport* in : std::vector<Inport*>(relay->out.connections())) inner_->disconnect(relay->out, *in);
  for (const auto& t : targets) {
    Inport* in = inner_->findInport(t);
    if (!in) throw NetworkError(info().type + ": no inner inport '" + t + "'");
    inner_->connect(relay->out, *in);
  }
  it->targets = targets;
}

Outport& CompositeProcessor::exposeOutport(const std::string& name, const std::string& source,
                                           std::string description) {
  Outport* from = inner_->findOutport(source);
  if (!from) throw NetworkError(info().type + ": no inner outport '" + source + "'");
  if (outport(name)) throw NetworkError(info().type + ": two outports named '" + name + "'");
  inner_->add(std::make_unique<CompositeOutput>(std::string(from->dataType()), from->dataColor()), outputId(name));
  outerOutports_.push_back(std::make_unique<GenericOutport>(
      name, std::string(from->dataType()), from->dataColor(),
      description.empty() ? from->description() : std::move(description)));
  addPort(*outerOutports_.back());
  exposedOutports_.push_back({outerOutports_.back().get(), {}});
  resourceOutport(name, source);
  return *outerOutports_.back();
}

void CompositeProcessor::resourceOutport(const std::string& name, const std::string& source) {
  auto it = std::find_if(exposedOutports_.begin(), exposedOutports_.end(),
                         [&](const ExposedOutport& e) { return e.outer->name() == name; });
  if (it == exposedOutports_.end()) throw NetworkError(info().type + ": no exposed outport '" + name + "'");
  Outport* from = inner_->findOutport(source);
  if (!from) throw NetworkError(info().type + ": no inner outport '" + source + "'");
  inner_->connect(*from, static_cast<CompositeOutput*>(inner_->find(outputId(name)))->in);
  it->source = source;
}

void CompositeProcessor::exposeInnerProperty(const std::string& innerPath) {
  for (const auto& e : exposedProperties_)
    if (e.first == innerPath) return;  // exposed already (grouping exposes the members' properties)
  Property* p = inner_->findProperty(innerPath);
  if (!p) throw NetworkError(info().type + ": no inner property '" + innerPath + "'");
  if (property(p->id()))
    throw NetworkError(info().type + ": cannot expose " + innerPath + ": a property '" + p->id() + "' is already there");
  exposeProperty(*p);
  exposedProperties_.emplace_back(innerPath, p);
}

void CompositeProcessor::unexposeInnerProperty(const std::string& innerPath) {
  auto it = std::find_if(exposedProperties_.begin(), exposedProperties_.end(),
                         [&](const auto& e) { return e.first == innerPath; });
  if (it == exposedProperties_.end()) return;
  removeProperty(*it->second);
  exposedProperties_.erase(it);
}

void CompositeProcessor::updateRequestedSizes() {
  for (const auto& e : exposedOutports_)
    static_cast<CompositeOutput*>(inner_->find(outputId(e.outer->name())))->size = innerRequestFor(*e.outer);
  evaluator_->propagateSizes();
  for (const auto& e : exposedInports_)
    e.outer->setRequestedSize(static_cast<CompositeInput*>(inner_->find(inputId(e.outer->name())))->out.requestedSize());
}

void CompositeProcessor::process(EvaluationContext& ctx) {
  for (const auto& e : exposedInports_) {
    auto* relay = static_cast<CompositeInput*>(inner_->find(inputId(e.outer->name())));
    // Inside, an inner inport is connected exactly when the outer one is,
    // so an optional inport left open outside is open inside too.
    const bool outside = e.outer->isConnected(), inside = !relay->out.connections().empty();
    if (outside && !inside) {
      for (const auto& t : e.targets) inner_->connect(relay->out, *inner_->findInport(t));
    } else if (!outside && inside) {
      for (Inport* in : std::vector<Inport*>(relay->out.connections())) inner_->disconnect(relay->out, *in);
    }
    relay->out.setAnyData(static_cast<GenericInport*>(e.outer)->anyData());
  }
  const auto report = evaluator_->evaluate(ctx);
  if (!report.complete) {
    // The outer outports keep their old data until the inside is done; the
    // status is that of the first inner work under way.
    if (report.unfinished.empty()) {
      continueLater(0.0f, "waiting for the next frame");
    } else {
      const Processor* p = report.unfinished.front();
      const auto s = p->status();
      continueLater(s.fraction(), p->id() + ": " + s.reason());
    }
    return;
  }
  std::string why;
  for (const auto& e : exposedOutports_) {
    const auto& sink = static_cast<CompositeOutput*>(inner_->find(outputId(e.outer->name())))->in;
    e.outer->setAnyData(sink.anyData());
    if (sink.anyData()) continue;
    for (Processor* p : evaluator_->order()) {
      const auto status = p->status();
      if (!status.isReady()) why += (why.empty() ? "" : "; ") + p->id() + ": " + status.toString();
    }
  }
  if (!why.empty()) throw std::runtime_error(info().type + ": its inside made no result (" + why + ")");
}

void CompositeProcessor::dropUnfinishedWork() {
  for (const auto& p : inner_->processors()) p->cancel();
}

}  // namespace voxflow
