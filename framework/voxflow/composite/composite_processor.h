#pragma once
// A processor that is a network: it owns a sub-network (its inside) and
// evaluates it with its own Evaluator when it runs.
//
//  - Ports: exposeInport("volume", {"render.volume", ...}) gives the
//    composite an inport whose data reaches those inner inports (through an
//    inner relay processor, "in-volume"); exposeOutport("image",
//    "compose.image") publishes an inner outport (through an inner sink,
//    "out-image"). Render sizes asked of the composite's outports travel
//    inside and come back out as the sizes its inports ask for.
//  - Properties: exposeInnerProperty(p) lists an inner property among the
//    composite's own. It is the same object, not a copy: it is saved once,
//    under its id, at the composite's level; a link or the editor that
//    changes it changes the inner processor, which invalidates the
//    composite. Inner links fan one exposed property out to several inner
//    processors.
//  - Laziness: an inner change invalidates the composite (Network::owner);
//    inside, only what changed re-runs, as in any network.
//
// Two kinds of composites: C++ classes that build their inside in the
// constructor (MotionEdges, SplitView), saved like any processor, and the
// generic `Composite` (composite.h), built in the editor by grouping
// processors or loaded from a composite file, saved with its inside.
#include <memory>
#include <string>
#include <vector>

#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/generic_port.h"
#include "voxflow/graph/network.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

class CompositeProcessor : public Processor {
 public:
  explicit CompositeProcessor(const ProcessorInfo& info);
  ~CompositeProcessor() override;

  Network& inner() { return *inner_; }
  const Network& inner() const { return *inner_; }

  struct ExposedInport {
    Inport* outer;
    std::vector<std::string> targets;  // inner "processor.inport" paths
  };
  struct ExposedOutport {
    Outport* outer;
    std::string source;  // inner "processor.outport"
  };
  const std::vector<ExposedInport>& exposedInports() const { return exposedInports_; }
  const std::vector<ExposedOutport>& exposedOutports() const { return exposedOutports_; }
  // The inner properties listed as this processor's, as "processor.property".
  std::vector<std::string> exposedPropertyPaths() const;

  void updateRequestedSizes() override;

 protected:
  // The size the inside is asked for on behalf of an exposed outport.
  // Default: what the outport's consumers ask; a composite that lays out
  // its inner result (SplitView) asks for its own share.
  virtual glm::ivec2 innerRequestFor(const Outport& exposed) const { return exposed.requestedSize(); }

  // Throw NetworkError for an unknown inner port or property, or a name
  // already taken, so a wrong id fails when the composite is built.
  Inport& exposeInport(const std::string& name, const std::vector<std::string>& innerInports,
                       std::string description = {});
  Outport& exposeOutport(const std::string& name, const std::string& innerOutport, std::string description = {});
  void exposeInnerProperty(const std::string& innerPath);
  // After the inside changed (a composite that rebuilds part of it): the
  // inner inports an exposed inport feeds, the inner outport an exposed
  // outport publishes.
  void unexposeInnerProperty(const std::string& innerPath);
  void retargetInport(const std::string& name, const std::vector<std::string>& innerInports);
  void resourceOutport(const std::string& name, const std::string& innerOutport);

  // Feeds the inports' data inside, evaluates the inside, publishes the
  // outputs; an inner failure becomes this processor's error, naming it.
  void process(EvaluationContext& ctx) override;
  // Inner work split across evaluations makes the composite's unfinished
  // too; cancelling it cancels the inner processors' work.
  void dropUnfinishedWork() override;

 private:
  std::unique_ptr<Network> inner_;
  std::unique_ptr<Evaluator> evaluator_;
  std::vector<std::unique_ptr<GenericInport>> outerInports_;
  std::vector<std::unique_ptr<GenericOutport>> outerOutports_;
  std::vector<ExposedInport> exposedInports_;
  std::vector<ExposedOutport> exposedOutports_;
  std::vector<std::pair<std::string, Property*>> exposedProperties_;
};

}  // namespace voxflow
