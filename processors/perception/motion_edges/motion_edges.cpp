#include "perception/motion_edges/motion_edges.h"

#include <algorithm>
#include <stdexcept>

#include "base/compositor/compositor.h"
#include "perception/draw/draw.h"
#include "voxflow/graph/event.h"
#include "perception/edge_detect/edge_detect.h"
#include "volume/raycaster/raycaster.h"
#include "volume/slice_renderer/slice_renderer.h"
#include "volume/time_step_selector/time_step_selector.h"

namespace voxflow {
namespace {

std::string offsetId(int o) { return o < 0 ? "m" + std::to_string(-o) : o == 0 ? "0" : "p" + std::to_string(o); }

// The offsets in composition order: farthest first, so nearer steps end on top.
std::vector<int> offsetsInOrder(int n, int m) {
  std::vector<int> out;
  for (int k = std::max(n, m); k >= 1; --k) {
    if (k <= n) out.push_back(-k);
    if (k <= m) out.push_back(k);
  }
  return out;
}

template <class P>
P& typedProperty(const Network& net, const std::string& path) {
  auto* p = dynamic_cast<P*>(net.findProperty(path));
  if (!p) throw std::logic_error("MotionEdges: inner property '" + path + "' is missing or of another type");
  return *p;
}

// Properties both renderers have: exposed once (render_0's), linked on to slice_0.
constexpr const char* kSharedRendererProperties[] = {"transfer_function", "opacity", "opacity_percentile",
                                                     "opacity_roi_min", "opacity_roi_max"};

// The processors every build keeps: their properties are MotionEdges' own.
bool isPermanent(const std::string& id) {
  return id == "select_0" || id == "render_0" || id == "slice_0" || id == "in-sequence" || id == "in-clip" ||
         id == "in-geometry" || id == "out-image";
}

}  // namespace

const ProcessorInfo MotionEdges::processorInfo{
    "MotionEdges", "Motion Edges", "Time",
    "The paper's motion edges in one node: renders the current step and the edges of N preceding (cold colours, "
    "older thinner) and M succeeding (warm colours) steps, composed by masking or blending (Fig. 1 left)."};

MotionEdges::MotionEdges() : CompositeProcessor(processorInfo) {
  Network& net = inner();
  net.add(std::make_unique<TimeStepSelector>(), "select_0");
  net.add(std::make_unique<RayCaster>(), "render_0");
  net.add(std::make_unique<SliceRenderer>(), "slice_0");
  net.connect("select_0.volume", "render_0.volume");
  net.connect("select_0.volume", "slice_0.volume");
  // The renderers share what they have in common; render_0's is exposed.
  for (const char* shared : kSharedRendererProperties) net.addLink({{"render_0", shared}, {"slice_0", shared}, false});
  exposeInport("sequence", {"select_0.sequence"}, "The time steps");
  exposeInport("clip", {"render_0.clip"}, "A shared clipping plane for every step (optional)");
  exposeInport("geometry", {"render_0.geometry"}, "Opaque geometry for the current step's rendering (optional)");
  exposeOutport("image", "render_0.image",
                "The current step with the edges of the preceding and succeeding steps");

  exposeInnerProperty("select_0.current");
  exposeInnerProperty("select_0.boundary");
  for (Property* p : std::initializer_list<Property*>{&preceding_, &succeeding_, &renderer_}) addProperty(*p);
  for (Property* p : net.find("render_0")->properties()) exposeInnerProperty("render_0." + p->id());
  for (Property* p : net.find("slice_0")->properties())
    if (std::find(std::begin(kSharedRendererProperties), std::end(kSharedRendererProperties), p->id()) ==
        std::end(kSharedRendererProperties))
      exposeInnerProperty("slice_0." + p->id());
  for (Property* p : std::initializer_list<Property*>{&kernel_, &channel_, &threshold_, &smoothing_, &minLength_,
                                                      &edgeRegion_, &coldRamp_, &warmRamp_, &thickness_, &falloff_,
                                                      &falloffSucceeding_, &compose_, &coverage_, &background_,
                                                      &tolerance_})
    addProperty(*p);
  preceding_.document(
      "N: how many earlier steps (t-1 .. t-N) add their edges in the cold colours; 0 none. A change rebuilds the "
      "inside.",
      "steps");
  succeeding_.document(
      "M: how many later steps (t+1 .. t+M) add their edges in the warm colours; 0 none. A change rebuilds the "
      "inside.",
      "steps");
  renderer_.document(
      "How every step is drawn: raycaster renders it in 3D (mode, camera, ... apply), slice draws one slice of it "
      "(axis, slice, position, ... apply), with the same transfer function and opacity.");
  kernel_.document("The derivative filter of every step's edges, as EdgeDetect's kernel (sobel, scharr, prewitt).");
  channel_.document(
      "What every step's edges are found in: luminance, alpha (the silhouette, the paper's edges) or depth; as "
      "EdgeDetect's channel.");
  threshold_.document("Only edges of at least this normalised gradient length show (a unit step reads 0.5).",
                      "gradient length (unit step = 0.5)");
  smoothing_.document(
      "Gaussian blur of each step's rendering before its edges are found (noisy scans); 0 is off. As EdgeDetect's "
      "smoothing.",
      "px");
  minLength_.document("Edge fragments with fewer pixels than this are dropped (noise); 0 keeps all.", "px");
  edgeRegion_.document(
      "Edges only inside this rectangle, a region of interest (e.g. the heart, not the chest wall); drawn with Ctrl + "
      "left drag on the canvas, cleared with Ctrl + click, shown as a thin grey frame. (0, 0, 1, 1): everywhere.",
      "fraction of the image, from its top-left corner");
  coldRamp_.document(
      "Colours of the preceding steps' edges: position 0 = t-1, 1 = t-N, the steps between evenly spaced; a key's "
      "alpha is the edges' opacity.");
  warmRamp_.document(
      "Colours of the succeeding steps' edges: position 0 = t+1, 1 = t+M, the steps between evenly spaced; a key's "
      "alpha is the edges' opacity.");
  thickness_.document("The edge width of t-1 and t+1; steps farther back get thinner by thickness_falloff.", "px");
  falloff_.document(
      "Each step farther from t multiplies the edge width by this (t-k: thickness * falloff^(k-1), at least 1 px), "
      "so older steps are thinner; 1 keeps every width.",
      "factor per step");
  falloffSucceeding_.document(
      "Thins the succeeding steps' edges by the falloff too; off, every succeeding edge is thickness wide.");
  compose_.document(
      "mask: the current rendering unchanged, the edges only where it shows the background (coverage); blend: the "
      "edges drawn over the rendering.");
  coverage_.document(
      "For mask, what \"shows the background\" means: background_color: no component differs from background_color "
      "by more than tolerance; alpha: alpha at most tolerance.");
  background_.document(
      "The background of the current rendering for mask (straight RGBA, compared with premultiplied pixels); the "
      "default (0,0,0,0) is the renderers' transparent background.");
  tolerance_.document(
      "How far a pixel of the current rendering may lie from the background and still let edges show through (mask).",
      "fraction of full intensity (0..1)");
}

MotionEdges::~MotionEdges() = default;

Processor& MotionEdges::currentRenderer() const {
  return *inner().find(renderer_.is("slice") ? "slice_0" : "render_0");
}

void MotionEdges::buildBranches() {
  Network& net = inner();
  std::vector<std::string> old;
  for (const auto& p : net.processors())
    if (!isPermanent(p->id())) old.push_back(p->id());
  for (const auto& id : old) net.remove(id);

  const bool slice = renderer_.is("slice");
  const Processor& base = currentRenderer();
  offsets_ = offsetsInOrder(preceding_.get(), succeeding_.get());
  std::vector<std::string> selectors{"select_0.sequence"};
  std::vector<std::string> clips{"render_0.clip"};
  std::string stackTop;
  for (int o : offsets_) {
    const std::string id = offsetId(o);
    const std::string select = "select_" + id, render = "render_" + id, edges = "edges_" + id;
    net.add(std::make_unique<TimeStepSelector>(), select);
    typedProperty<IntProperty>(net, select + ".offset").set(o);
    net.addLink({{"select_0", "current"}, {select, "current"}, false});
    net.addLink({{"select_0", "boundary"}, {select, "boundary"}, false});
    selectors.push_back(select + ".sequence");
    if (slice) net.add(std::make_unique<SliceRenderer>(), render);
    else net.add(std::make_unique<RayCaster>(), render);
    if (!slice) clips.push_back(render + ".clip");
    net.connect(select + ".volume", render + ".volume");
    for (const Property* p : base.properties()) net.addLink({{base.id(), p->id()}, {render, p->id()}, false});
    net.add(std::make_unique<EdgeDetect>(), edges);
    net.connect(render + ".image", edges + ".image");
    if (stackTop.empty()) {
      stackTop = edges;
    } else {
      net.add(std::make_unique<Compositor>(), "stack_" + id);
      net.connect(edges + ".image", "stack_" + id + ".a");
      net.connect(stackTop + ".image", "stack_" + id + ".b");
      stackTop = "stack_" + id;
    }
  }
  retargetInport("sequence", selectors);
  retargetInport("clip", clips);
  if (stackTop.empty()) {
    resourceOutport("image", base.id() + ".image");
  } else {
    net.add(std::make_unique<Compositor>(), "compose");
    resourceOutport("image", "compose.image");
  }
  ++builds_;
  applyEdgeLook();
  applyComposition();
}

void MotionEdges::applyEdgeLook() {
  const Network& net = inner();
  const int n = preceding_.get(), m = succeeding_.get();
  for (int o : offsets_) {
    const std::string e = "edges_" + offsetId(o) + ".";
    for (const Property* p :
         std::initializer_list<const Property*>{&kernel_, &channel_, &threshold_, &smoothing_, &minLength_})
      net.findProperty(e + p->id())->copyValueFrom(*p);
    net.findProperty(e + "region")->copyValueFrom(edgeRegion_);
    typedProperty<ColorProperty>(net, e + "color")
        .set(motion::offsetColor(o, n, m, coldRamp_.get(), warmRamp_.get()));
    typedProperty<FloatProperty>(net, e + "thickness")
        .set(motion::offsetThickness(o, thickness_.get(), falloff_.get(), falloffSucceeding_.get()));
  }
}

void MotionEdges::applyComposition() {
  Network& net = inner();
  Processor* compose = net.find("compose");
  if (!compose) return;
  // mask: the current rendering masks the edges; blend: edges over it.
  const bool mask = compose_.is("mask");
  std::string stack;
  for (int o : offsets_) stack = (stack.empty() ? "edges_" : "stack_") + offsetId(o);
  Outport* current = currentRenderer().outport("image");
  Outport* edges = net.findOutport(stack + ".image");
  Inport* a = compose->inport("a");
  Inport* b = compose->inport("b");
  Outport* wantA = mask ? current : edges;
  Outport* wantB = mask ? edges : current;
  if (!net.isConnected(*wantA, *a)) net.connect(*wantA, *a);
  if (!net.isConnected(*wantB, *b)) net.connect(*wantB, *b);
  typedProperty<OptionProperty>(net, "compose.mode").set(mask ? "mask" : "blend");
  for (const Property* p : std::initializer_list<const Property*>{&coverage_, &background_, &tolerance_})
    net.findProperty("compose." + p->id())->copyValueFrom(*p);
}

void MotionEdges::process(EvaluationContext& ctx) {
  // Change tracking decides what to redo: the structure, the edge look, the
  // composition; renderer and time properties are the inner ones already.
  auto modified = [](std::initializer_list<const Property*> ps) {
    return std::any_of(ps.begin(), ps.end(), [](const Property* p) { return p->isModified(); });
  };
  if (builds_ == 0 || modified({&preceding_, &succeeding_, &renderer_})) {
    buildBranches();
  } else {
    if (modified({&kernel_, &channel_, &threshold_, &smoothing_, &minLength_, &edgeRegion_, &coldRamp_, &warmRamp_,
                  &thickness_, &falloff_, &falloffSucceeding_}))
      applyEdgeLook();
    if (modified({&compose_, &coverage_, &background_, &tolerance_})) applyComposition();
  }
  CompositeProcessor::process(ctx);
  frameEdgeRegion();
}

void MotionEdges::frameEdgeRegion() {
  // The frame goes on the finished picture, once: an output still waiting
  // for its inside is the one already framed.
  Outport* out = outport("image");
  const auto data = out->anyData();
  if (!data || data == framedImage_ || isWholeImage(edgeRegion_.get()) || offsets_.empty()) return;
  auto framed = std::make_shared<Image>(*std::static_pointer_cast<const Image>(data));
  const glm::ivec4 r = regionPixels(edgeRegion_.get(), framed->width(), framed->height());
  // One pixel outside the kept pixels where there is room, so the frame
  // covers no edge.
  const glm::ivec2 lo = glm::max(glm::ivec2(r.x, r.y) - 1, glm::ivec2(0));
  const glm::ivec2 hi = glm::min(glm::ivec2(r.z, r.w) + 1, glm::ivec2(framed->width(), framed->height()));
  strokeRect(*framed, lo, hi - lo, glm::vec4(0.55f, 0.55f, 0.55f, 1.0f));
  framedImage_ = framed;
  out->setAnyData(framedImage_);
}

void MotionEdges::handleEvent(Event& event) {
  // Ctrl + left drag draws the edge region, from the press to the mouse;
  // a Ctrl + click (under two pixels) clears it. Anything else goes to the
  // exposed properties (the camera's trackball).
  auto* mouse = dynamic_cast<MouseEvent*>(&event);
  if (!mouse) return CompositeProcessor::handleEvent(event);
  using A = MouseEvent::Action;
  const glm::vec2 at = glm::clamp(mouse->normalizedPosition(), glm::vec2(0.0f), glm::vec2(1.0f));
  if (mouse->action() == A::Press && mouse->button() == MouseButton::Left && (mouse->modifiers() & Control) != 0) {
    drawingRegion_ = true;
    regionStart_ = at;
  }
  if (!drawingRegion_) return CompositeProcessor::handleEvent(event);
  const glm::vec2 lo = glm::min(regionStart_, at), hi = glm::max(regionStart_, at);
  const glm::vec2 pixels = (hi - lo) * glm::vec2(glm::max(mouse->viewSize(), glm::ivec2(1)));
  const bool click = pixels.x < 2.0f || pixels.y < 2.0f;
  if ((mouse->action() == A::Move || mouse->action() == A::Release) && !click)
    edgeRegion_.set(glm::vec4(lo, hi));
  if (mouse->action() == A::Release) {
    if (click) edgeRegion_.set(glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    drawingRegion_ = false;
  }
  event.markHandled();
}

}  // namespace voxflow
