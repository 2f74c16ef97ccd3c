#pragma once
// A node of the network. A processor declares its ports and properties in
// its constructor (and does nothing else there), and does its work in
// process(). Its class's static ProcessorInfo says what it is.
//
//   class Threshold : public Processor {
//    public:
//     static const ProcessorInfo processorInfo;
//     Threshold() : Processor(processorInfo) { addPort(in_); addPort(out_); addProperty(level_); }
//    protected:
//     void process(EvaluationContext&) override { out_.setData(...in_.data()...); }
//    private:
//     DataInport<Volume> in_{"volume"};
//     DataOutport<Volume> out_{"volume"};
//     FloatProperty level_{"level", "Level", 0.5f, 0.0f, 1.0f};
//   };
//
// The evaluator calls run(), which checks readiness, rebuilds resources when
// they are invalid, calls process(), times it, and turns an exception into
// the processor's error status (never a crash).
//
// Long work may be split across evaluations when the context has a deadline
// (the editor's frame budget, EvaluationContext::deadline): process() does
// part of it, calls continueLater(fraction, what) and returns; the outports
// keep what they held, the processor stays invalid and shows "working", and
// the next evaluation runs it again. There, continuesUnfinishedWork() says
// whether nothing it depends on changed meanwhile (go on) or something did
// (start over: a newer change supersedes running work). cancel() drops it.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "voxflow/graph/evaluation_context.h"
#include "voxflow/graph/invalidation.h"
#include "voxflow/graph/port.h"
#include "voxflow/graph/processor_info.h"
#include "voxflow/graph/processor_status.h"
#include "voxflow/properties/property.h"

namespace voxflow {

class Event;
class Network;

struct RunStats {
  std::uint64_t runCount = 0;
  std::chrono::microseconds lastRunTime{0};
};

class Processor {
 public:
  explicit Processor(const ProcessorInfo& info);
  virtual ~Processor();
  Processor(const Processor&) = delete;
  Processor& operator=(const Processor&) = delete;

  const ProcessorInfo& info() const { return info_; }
  const std::string& id() const { return id_; }
  bool isSink() const { return info_.isSink; }

  const std::vector<Inport*>& inports() const { return inports_; }
  const std::vector<Outport*>& outports() const { return outports_; }
  const std::vector<Property*>& properties() const { return properties_; }
  Inport* inport(std::string_view name) const;
  Outport* outport(std::string_view name) const;
  Property* property(std::string_view id) const;

  // Marks this processor at least `level` invalid. Nothing downstream is
  // touched: a consumer re-runs when the data on one of its inports changes
  // (Inport::hasChanged), so an outport whose data stays the same object
  // re-runs nobody. Inside a composite, the composite is invalidated too.
  void invalidate(InvalidationLevel level = InvalidationLevel::InvalidOutput);
  InvalidationLevel invalidationLevel() const { return level_; }
  bool isValid() const { return level_ == InvalidationLevel::Valid; }
  // Invalid, or an inport reads changed data: the next evaluation runs it.
  bool needsRun() const;
  // The network this processor is in (null before it is added).
  Network* network() const { return network_; }

  // Ready (inputs present), not ready (and why), or the error of the last run.
  ProcessorStatus status() const;
  const RunStats& stats() const { return stats_; }

  // Called by the evaluator for an invalid processor.
  void run(EvaluationContext& ctx);

  // Work begun and not finished (continueLater): the next evaluation goes on.
  bool hasUnfinishedWork() const { return unfinished_.has_value(); }
  // Drops unfinished work (the editor's cancel button): the processor keeps
  // its old outputs and shows "cancelled" as its error until something it
  // depends on changes. Returns false when there was no unfinished work.
  bool cancel();

  // Delivers an event here, then (unless handled) upstream; see event.h.
  void propagateEvent(Event& event);

  // Sets the requested size of the inports from that of the outports
  // (render sizes travel from the canvas upstream). Default: every inport
  // asks for the largest size asked of an outport of its data type; a
  // canvas asks for its size, a split view for half of its width.
  virtual void updateRequestedSizes();

  // The derived stage: computes this processor's derived properties
  // (Property::isDerived) from its other properties and requested sizes.
  // The evaluator calls it after the size pass, producers first, before
  // anything runs; links carry derived values on to processors that are
  // not upstream of this one. Default: nothing is derived.
  virtual void updateDerived() {}

  // The properties whose values changed since the last successful run.
  std::vector<Property*> modifiedProperties() const;

  // Opaque per-node state of the editor (node position), saved in workspaces.
  nlohmann::json& editorData() { return editorData_; }
  const nlohmann::json& editorData() const { return editorData_; }

 protected:
  void addPort(Inport& port);
  void addPort(Outport& port);
  void addProperty(Property& property);
  // Lists a property of another processor (inside a composite) among this
  // one's: the same object, not a copy; it stays its processor's.
  void exposeProperty(Property& property);
  // Removes a port or property added before (composites and placeholders
  // whose ports change); it must be disconnected/unlinked first.
  void removePort(Port& port);
  void removeProperty(Property& property);

  virtual void process(EvaluationContext& ctx) = 0;
  // From process(): this run did `fraction` of the work (in [0,1]) and
  // `what` is being done; run again in the next evaluation. Only when the
  // context has a deadline: without one, process() finishes its work.
  void continueLater(float fraction, std::string what);
  // In process(): whether this run goes on with the work the last run left
  // unfinished, nothing having changed since (no property, no inport's
  // data, no requested size). False on a first run and after a change.
  bool continuesUnfinishedWork() const { return continuing_; }
  // Frees what unfinished work holds (a thread, a half-rendered target);
  // called by cancel(). Default: nothing.
  virtual void dropUnfinishedWork() {}
  // Rebuild shaders and buffers; runs before process() when the processor is
  // InvalidResources (a property that changes a #define, the first run).
  virtual void initializeResources(EvaluationContext&) {}
  // Why the processor cannot run now, or nullopt. Default: every required
  // inport is connected and has data.
  virtual std::optional<std::string> notReadyReason() const;
  // Handle an event arriving here. Default: offer it to the properties (a
  // camera's trackball).
  virtual void handleEvent(Event& event);
  // Pass an unhandled event upstream. Default: to every inport's sources;
  // layout processors override it to rewrite coordinates per inport.
  virtual void forwardEvent(Event& event);
  static void forwardTo(Inport& port, Event& event);

 private:
  friend class Network;
  friend class Property;
  void propertyChanged(Property& property);

  const ProcessorInfo& info_;
  std::string id_;
  Network* network_ = nullptr;
  std::vector<Inport*> inports_;
  std::vector<Outport*> outports_;
  std::vector<Property*> properties_;
  InvalidationLevel level_ = InvalidationLevel::InvalidResources;
  std::optional<std::string> error_;
  struct Unfinished {
    float fraction;
    std::string what;
  };
  std::optional<Unfinished> unfinished_;
  bool continuing_ = false;
  bool changedSinceRun_ = true;  // invalidate() since the last run began
  RunStats stats_;
  nlohmann::json editorData_ = nlohmann::json::object();
};

}  // namespace voxflow
