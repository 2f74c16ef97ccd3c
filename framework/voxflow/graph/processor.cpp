#include "voxflow/graph/processor.h"

#include <stdexcept>

#include "voxflow/graph/event.h"
#include "voxflow/graph/network.h"

namespace voxflow {

Processor::Processor(const ProcessorInfo& info) : info_(info) {}
Processor::~Processor() = default;

Inport* Processor::inport(std::string_view name) const {
  for (auto* p : inports_)
    if (p->name() == name) return p;
  return nullptr;
}

Outport* Processor::outport(std::string_view name) const {
  for (auto* p : outports_)
    if (p->name() == name) return p;
  return nullptr;
}

Property* Processor::property(std::string_view id) const {
  for (auto* p : properties_)
    if (p->id() == id) return p;
  return nullptr;
}

void Processor::addPort(Inport& port) {
  if (inport(port.name())) throw std::logic_error(info_.type + ": two inports named '" + port.name() + "'");
  port.owner_ = this;
  inports_.push_back(&port);
}

void Processor::addPort(Outport& port) {
  if (outport(port.name())) throw std::logic_error(info_.type + ": two outports named '" + port.name() + "'");
  port.owner_ = this;
  outports_.push_back(&port);
}

void Processor::addProperty(Property& p) {
  if (property(p.id())) throw std::logic_error(info_.type + ": two properties with id '" + p.id() + "'");
  p.owner_ = this;
  properties_.push_back(&p);
}

void Processor::exposeProperty(Property& p) {
  if (property(p.id())) throw std::logic_error(info_.type + ": two properties with id '" + p.id() + "'");
  properties_.push_back(&p);
}

void Processor::invalidate(InvalidationLevel level) {
  if (level > level_) level_ = level;
  changedSinceRun_ = true;
  if (network_ && network_->owner()) network_->owner()->invalidate(InvalidationLevel::InvalidOutput);
}

bool Processor::needsRun() const {
  if (!isValid()) return true;
  for (auto* in : inports_)
    if (in->hasChanged()) return true;
  return false;
}

std::vector<Property*> Processor::modifiedProperties() const {
  std::vector<Property*> out;
  for (auto* p : properties_)
    if (p->isModified()) out.push_back(p);
  return out;
}

void Processor::removePort(Port& port) {
  std::erase(inports_, &port);
  std::erase(outports_, &port);
}

void Processor::removeProperty(Property& property) { std::erase(properties_, &property); }

void Processor::propertyChanged(Property& property) {
  invalidate(property.invalidationLevel());
  // A property a composite exposes is one object seen from two networks:
  // its processor's (inner links) and the composite's (links made outside,
  // such as MotionEdges.current -> MotionLegend.current). Follow the links
  // of every enclosing network that lists it as its composite's own, or a
  // change made inside (a --set, the slider, Play) never leaves the
  // composite and a linked legend shows a stale time step.
  for (Network* net = network_; net;) {
    net->propagateLinks(property);
    Processor* composite = net->owner();
    if (!composite || composite->property(property.id()) != &property) break;
    net = composite->network_;
  }
}

std::optional<std::string> Processor::notReadyReason() const {
  for (auto* in : inports_) {
    if (in->isOptional() && !in->isConnected()) continue;
    if (!in->isConnected()) return "nothing is connected to inport '" + in->name() + "' (" +
                                   std::string(in->dataType()) + ")";
    if (!in->hasData()) {
      for (auto* o : in->connections())
        if (!o->hasData()) return "no data on inport '" + in->name() + "' (" + o->path() + " has none)";
    }
  }
  return std::nullopt;
}

ProcessorStatus Processor::status() const {
  if (error_) return ProcessorStatus::error(*error_);
  if (unfinished_) return ProcessorStatus::working(unfinished_->fraction, unfinished_->what);
  if (auto reason = notReadyReason()) return ProcessorStatus::notReady(*reason);
  return ProcessorStatus::ready();
}

void Processor::continueLater(float fraction, std::string what) {
  unfinished_ = Unfinished{fraction < 0.0f ? 0.0f : fraction > 1.0f ? 1.0f : fraction, std::move(what)};
}

bool Processor::cancel() {
  if (!unfinished_) return false;
  dropUnfinishedWork();
  unfinished_.reset();
  error_ = "cancelled before it finished; change one of its properties to run it again";
  level_ = InvalidationLevel::Valid;  // not retried until something changes
  return true;
}

void Processor::run(EvaluationContext& ctx) {
  error_.reset();
  // Going on with unfinished work only if nothing changed since it began.
  const bool hadUnfinished = unfinished_.has_value();
  continuing_ = hadUnfinished && !changedSinceRun_;
  for (auto* in : inports_)
    if (in->hasChanged()) continuing_ = false;
  unfinished_.reset();
  if (notReadyReason()) {
    changedSinceRun_ = false;
    for (auto* o : outports_) o->clearData();
    if (hadUnfinished) dropUnfinishedWork();
    // Stays invalid: it runs as soon as its inputs arrive.
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  bool done = false;
  try {
    if (level_ == InvalidationLevel::InvalidResources) initializeResources(ctx);
    process(ctx);
    done = true;
  } catch (const std::exception& e) {
    error_ = e.what();
    for (auto* o : outports_) o->clearData();
  } catch (...) {
    // A plugin's processor is foreign code and may throw anything.
    error_ = "failed with an exception that is not a std::exception";
    for (auto* o : outports_) o->clearData();
  }
  // What it read is seen either way: a failure is not retried until
  // something changes. Property changes count as handled only when the work
  // they asked for was done or begun (continueLater: the processor keeps
  // what it began), so the next run after a failure (and a fix) redoes it.
  for (auto* in : inports_) in->markSeen();
  // After process(): what it set on itself while working is no outside change.
  changedSinceRun_ = false;
  if (done) {
    for (auto* p : properties_)
      if (p->owner_ == this) p->modified_ = false;  // a composite's exposed ones are its inner processors' to clear
  } else {  // failed: what was begun is gone
    dropUnfinishedWork();
    unfinished_.reset();
  }
  stats_.runCount++;
  stats_.lastRunTime =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
  // Unfinished: runs again in the next evaluation (its resources are built).
  // A failed processor is "valid" too: it is not retried until something
  // it depends on changes, so a broken file is not re-read every frame.
  level_ = unfinished_ ? InvalidationLevel::InvalidOutput : InvalidationLevel::Valid;
}

void Processor::updateRequestedSizes() {
  // An inport passes on what is asked of the outports of its own data type:
  // an image operator asks its input image for its output's size, while a
  // volume inport, or a side-data inport next to an image, asks for nothing.
  for (auto* in : inports_) {
    glm::ivec2 size(0);
    for (auto* out : outports_)
      if (out->dataType() == in->dataType()) size = glm::max(size, out->requestedSize());
    in->setRequestedSize(size);
  }
}

void Processor::propagateEvent(Event& event) {
  if (!event.visited_.insert(this).second) return;
  handleEvent(event);
  if (!event.isHandled()) forwardEvent(event);
}

void Processor::handleEvent(Event& event) {
  for (auto* p : properties_) {
    p->handleEvent(event);
    if (event.isHandled()) return;
  }
}

void Processor::forwardEvent(Event& event) {
  for (auto* in : inports_) {
    forwardTo(*in, event);
    if (event.isHandled()) return;
  }
}

void Processor::forwardTo(Inport& port, Event& event) {
  for (auto* out : port.connections()) {
    out->owner()->propagateEvent(event);
    if (event.isHandled()) return;
  }
}

}  // namespace voxflow
