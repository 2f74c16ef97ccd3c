#include "motion_edges/motion_edges.h"

#include <stdexcept>

#include "compositor/compositor.h"
#include "edge_detect/edge_detect.h"
#include "raycaster/raycaster.h"
#include "slice_renderer/slice_renderer.h"
#include "time_step_selector/time_step_selector.h"

namespace voxflow {
namespace {

// Feeds the outer inport's sequence into the internal network.
class SequenceFeed : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"MotionEdges.SequenceFeed", "Sequence", "Internal",
                                                  "The sequence MotionEdges was given."};
  SequenceFeed() : Processor(processorInfo) { addPort(out); }
  void feed(std::shared_ptr<const VolumeSequence> s) {
    if (s == sequence) return;
    sequence = std::move(s);
    invalidate();
  }
  VolumeSequenceOutport out{"sequence"};
  std::shared_ptr<const VolumeSequence> sequence;

 protected:
  void process(EvaluationContext&) override { out.setData(sequence); }
};

// The internal network's sink: asks for MotionEdges' requested size.
class ResultSink : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"MotionEdges.Result", "Result", "Internal",
                                                  "What MotionEdges outputs.", true};
  ResultSink() : Processor(processorInfo) { addPort(in); }
  void updateRequestedSizes() override { in.setRequestedSize(size); }
  ImageInport in{"image"};
  glm::ivec2 size{0};

 protected:
  void process(EvaluationContext&) override {}
};

std::string offsetId(int o) { return o < 0 ? "m" + std::to_string(-o) : o == 0 ? "0" : "p" + std::to_string(o); }

void setProperty(Network& net, const std::string& path, const nlohmann::json& value) {
  Property* p = net.findProperty(path);
  if (!p) throw std::logic_error("MotionEdges: internal property '" + path + "' is missing");
  if (auto err = p->fromJson(value)) throw std::runtime_error("MotionEdges: " + path + ": " + *err);
}

void copyProperty(Network& net, const std::string& path, const Property& from) {
  Property* p = net.findProperty(path);
  if (!p) throw std::logic_error("MotionEdges: internal property '" + path + "' is missing");
  if (auto err = p->fromJson(from.toJson())) throw std::runtime_error("MotionEdges: " + path + ": " + *err);
}

// The offsets in composition order: farthest first, so nearer steps end on top.
std::vector<int> offsetsInOrder(int n, int m) {
  std::vector<int> out;
  for (int k = std::max(n, m); k >= 1; --k) {
    if (k <= n) out.push_back(-k);
    if (k <= m) out.push_back(k);
  }
  return out;
}

}  // namespace

const ProcessorInfo MotionEdges::processorInfo{
    "MotionEdges", "Motion Edges", "Time",
    "The paper's motion edges in one node: renders the current step and the edges of N preceding (cold colours, "
    "older thinner) and M succeeding (warm colours) steps, composed by masking or blending (Fig. 1 left)."};

MotionEdges::MotionEdges() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  for (Property* p : std::initializer_list<Property*>{
           &current_, &boundary_, &preceding_, &succeeding_, &renderer_, &mode_, &transferFunction_,
           &samplingRate_, &isoValue_, &shading_, &camera_, &sliceAxis_, &slicePosition_, &sliceRegion_,
           &kernel_, &channel_, &threshold_, &coldRamp_, &warmRamp_, &thickness_, &falloff_,
           &falloffSucceeding_, &compose_, &coverage_, &background_, &tolerance_})
    addProperty(*p);
  coldRamp_.setDescription("Colours of the preceding steps' edges: position 0 = t-1, 1 = t-N");
  warmRamp_.setDescription("Colours of the succeeding steps' edges: position 0 = t+1, 1 = t+M");
}

// The internal network holds GL objects (ray casters): destroyed here,
// while the application's context is still current.
MotionEdges::~MotionEdges() = default;

std::string MotionEdges::structureKey() const {
  return renderer_.get() + "/" + std::to_string(preceding_.get()) + "/" + std::to_string(succeeding_.get());
}

void MotionEdges::build() {
  evaluator_.reset();
  net_ = std::make_unique<Network>();
  Network& net = *net_;
  net.add(std::make_unique<SequenceFeed>(), "sequence");
  const bool slice = renderer_.is("slice");
  auto offsets = offsetsInOrder(preceding_.get(), succeeding_.get());
  offsets.push_back(0);
  std::string stackTop;
  for (int o : offsets) {
    const std::string id = offsetId(o);
    net.add(std::make_unique<TimeStepSelector>(), "select_" + id);
    net.connect("sequence.sequence", "select_" + id + ".sequence");
    setProperty(net, "select_" + id + ".offset", o);
    if (slice) net.add(std::make_unique<SliceRenderer>(), "render_" + id);
    else net.add(std::make_unique<RayCaster>(), "render_" + id);
    net.connect("select_" + id + ".volume", "render_" + id + ".volume");
    if (o == 0) continue;
    net.add(std::make_unique<EdgeDetect>(), "edges_" + id);
    net.connect("render_" + id + ".image", "edges_" + id + ".image");
    if (stackTop.empty()) {
      stackTop = "edges_" + id;
    } else {
      net.add(std::make_unique<Compositor>(), "stack_" + id);
      net.connect("edges_" + id + ".image", "stack_" + id + ".a");
      net.connect(stackTop + ".image", "stack_" + id + ".b");
      stackTop = "stack_" + id;
    }
  }
  net.add(std::make_unique<ResultSink>(), "result");
  if (stackTop.empty()) {
    net.connect("render_0.image", "result.image");
  } else {
    net.add(std::make_unique<Compositor>(), "compose");
    net.connect("compose.image", "result.image");
  }
  builtKey_ = structureKey();
  // Composition wiring depends on `compose`: made in sync().
  evaluator_ = std::make_unique<Evaluator>(net);
  ++builds_;
}

void MotionEdges::sync() {
  Network& net = *net_;
  const int n = preceding_.get(), m = succeeding_.get();
  const bool slice = renderer_.is("slice");
  auto offsets = offsetsInOrder(n, m);
  offsets.push_back(0);
  for (int o : offsets) {
    const std::string id = offsetId(o);
    setProperty(net, "select_" + id + ".current", current_.get());
    copyProperty(net, "select_" + id + ".boundary", boundary_);
    const std::string r = "render_" + id;
    if (slice) {
      copyProperty(net, r + ".axis", sliceAxis_);
      copyProperty(net, r + ".position", slicePosition_);
      copyProperty(net, r + ".region", sliceRegion_);
      copyProperty(net, r + ".transfer_function", transferFunction_);
    } else {
      for (const Property* p : std::initializer_list<const Property*>{&mode_, &transferFunction_, &samplingRate_,
                                                                      &isoValue_, &shading_, &camera_})
        copyProperty(net, r + "." + p->id(), *p);
    }
    if (o == 0) continue;
    const std::string e = "edges_" + id;
    copyProperty(net, e + ".kernel", kernel_);
    copyProperty(net, e + ".channel", channel_);
    copyProperty(net, e + ".threshold", threshold_);
    const glm::vec4 c = motion::offsetColor(o, n, m, coldRamp_.get(), warmRamp_.get());
    setProperty(net, e + ".color", {c.r, c.g, c.b, c.a});
    setProperty(net, e + ".thickness",
                motion::offsetThickness(o, thickness_.get(), falloff_.get(), falloffSucceeding_.get()));
  }
  if (Processor* compose = net.find("compose")) {
    // mask: the current rendering masks the edges; blend: edges over it.
    const bool mask = compose_.is("mask");
    const std::string edges = offsets.size() > 1 ? [&] {
      std::string top;
      for (int o : offsets)
        if (o != 0) top = (top.empty() ? "edges_" : "stack_") + offsetId(o);
      return top;
    }() : std::string();
    Outport* current = net.findOutport("render_0.image");
    Outport* stack = net.findOutport(edges + ".image");
    Inport* a = compose->inport("a");
    Inport* b = compose->inport("b");
    Outport* wantA = mask ? current : stack;
    Outport* wantB = mask ? stack : current;
    if (!net.isConnected(*wantA, *a) || !net.isConnected(*wantB, *b)) {
      for (Inport* in : {a, b})
        for (Outport* o : std::vector<Outport*>(in->connections())) net.disconnect(*o, *in);
      net.connect(*wantA, *a);
      net.connect(*wantB, *b);
    }
    setProperty(net, "compose.mode", mask ? "mask" : "blend");
    copyProperty(net, "compose.coverage", coverage_);
    copyProperty(net, "compose.background_color", background_);
    copyProperty(net, "compose.tolerance", tolerance_);
  }
}

void MotionEdges::process(EvaluationContext& ctx) {
  if (!net_ || builtKey_ != structureKey()) build();
  static_cast<SequenceFeed*>(net_->find("sequence"))->feed(in_.data());
  sync();
  auto* result = static_cast<ResultSink*>(net_->find("result"));
  result->size = out_.requestedSize();
  evaluator_->evaluate(ctx);
  // What the sink's inport holds now: null when something upstream failed.
  auto image = result->in.data();
  if (!image) {
    std::string why;
    for (Processor* p : evaluator_->order()) {
      const auto status = p->status();
      if (!status.isReady()) why += (why.empty() ? "" : "; ") + p->id() + ": " + status.toString();
    }
    throw std::runtime_error("MotionEdges: the internal network made no image (" + why + ")");
  }
  out_.setData(std::move(image));
}

}  // namespace voxflow
