#pragma once
// Shared by the motion tests (tests/unit/test_motion_*.cpp and
// tests/gl/test_motion_*.cpp): image sources and sinks, and the atomic
// motion-edges / difference networks built from the standard processors
// the way the figure workspaces build them.
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "base/canvas/canvas.h"
#include "base/compositor/compositor.h"
#include "perception/difference_compositor/difference_compositor.h"
#include "perception/edge_detect/edge_detect.h"
#include "perception/motion_colors.h"
#include "perception/motion_legend/motion_legend.h"
#include "volume/time_step_selector/time_step_selector.h"
#include "voxflow/graph/event.h"
#include "voxflow/graph/network.h"
#include "voxflow/ports/image_port.h"
#include "volume/volume_source/volume_source.h"

namespace voxflow::motion_test {

// Emits a fixed image, or one of the size asked of it filled with a colour.
class ImageSource : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"TestImageSource", "Test Image Source", "Test", "An image."};
  ImageSource() : Processor(processorInfo) { addPort(out); }
  ImageOutport out{"image"};
  std::shared_ptr<const Image> fixed;
  glm::vec4 fill{1.0f};
  glm::ivec2 lastRequest{-1};
  // Mouse events that reached it: position and view size.
  std::vector<std::pair<glm::vec2, glm::ivec2>> events;

 protected:
  void process(EvaluationContext&) override {
    lastRequest = out.requestedSize();
    if (fixed) {
      out.setData(fixed);
      return;
    }
    const glm::ivec2 s = glm::max(out.requestedSize(), glm::ivec2(1));
    out.setData(std::make_shared<Image>(s.x, s.y, fill, 0.5f));
  }
  void handleEvent(Event& e) override {
    if (auto* m = dynamic_cast<MouseEvent*>(&e)) events.emplace_back(m->position(), m->viewSize());
  }
};

template <class P>
P& add(Network& net, const std::string& id) {
  return static_cast<P&>(net.add(std::make_unique<P>(), id));
}

inline void set(Network& net, const std::string& path, const nlohmann::json& value) {
  Property* p = net.findProperty(path);
  if (!p) throw std::runtime_error("no property " + path);
  if (auto err = p->fromJson(value)) throw std::runtime_error(path + ": " + *err);
}

// Whether the outline of a shape passes within `radius` pixels of the pixel
// centre p: `inside` (pixel coordinates -> bool) differs somewhere on the
// centre and on rings of sample points around it (every ~0.35 px).
template <class Inside>
bool nearOutline(glm::vec2 p, float radius, const Inside& inside) {
  const bool c = inside(p);
  for (float r = 0.5f; r <= radius + 1e-4f; r += 0.5f) {
    const int n = std::max(8, static_cast<int>(2.0f * 3.14159265f * r / 0.35f));
    for (int i = 0; i < n; ++i) {
      const float a = 2.0f * 3.14159265f * i / n;
      if (inside(p + r * glm::vec2(std::cos(a), std::sin(a))) != c) return true;
    }
  }
  return false;
}

// The parameters of the motion-edge pattern (MotionEdges' defaults).
struct EdgePattern {
  int preceding = 3;
  int succeeding = 3;
  int current = 3;
  float thickness = 3.0f;
  float falloff = 0.7f;
  bool falloffSucceeding = false;
  float threshold = 0.1f;
  std::string channel = "alpha";
  bool mask = true;  // compose: mask (true) or blend
  TransferFunction cold = motion::defaultColdRamp();
  TransferFunction warm = motion::defaultWarmRamp();
};

inline std::string offsetId(int offset) {
  return offset < 0 ? "m" + std::to_string(-offset) : offset == 0 ? "0" : "p" + std::to_string(offset);
}

// The Fig. 1-left pattern from atomic processors, as the fig1 workspace
// wires it: source.sequence -> select_<o> (current linked) -> render_<o>
// (made by `renderer`, which returns the processor's id and its volume
// inport) -> edges_<o> (o != 0) -> edges stacked nearest-in-time on top
// (stack_<o>, Compositor blend) -> final Compositor "compose" (mask: current
// rendering over the edges where it is background; blend: edges over it).
// Returns the id of the processor whose outport "image" is the result.
using RendererFactory = std::function<std::string(Network&, int offset)>;

inline std::string buildEdgePattern(Network& net, const std::string& sequencePath, const EdgePattern& p,
                                    const RendererFactory& renderer) {
  std::string firstSelector;
  std::string edgesTop;  // the stack so far (nearest on top)
  // Order: farthest first, so nearer steps are composed over them.
  std::vector<int> offsets;
  for (int k = std::max(p.preceding, p.succeeding); k >= 1; --k) {
    if (k <= p.preceding) offsets.push_back(-k);
    if (k <= p.succeeding) offsets.push_back(k);
  }
  offsets.push_back(0);
  for (int o : offsets) {
    const std::string sel = "select_" + offsetId(o);
    add<TimeStepSelector>(net, sel);
    net.connect(sequencePath, sel + ".sequence");
    set(net, sel + ".offset", o);
    if (firstSelector.empty()) {
      firstSelector = sel;
      set(net, sel + ".current", p.current);
    } else {
      net.addLink({{firstSelector, "current"}, {sel, "current"}, true});
    }
    const std::string r = renderer(net, o);
    net.connect(sel + ".volume", r + ".volume");
    if (o == 0) continue;
    const std::string e = "edges_" + offsetId(o);
    add<EdgeDetect>(net, e);
    net.connect(r + ".image", e + ".image");
    const glm::vec4 c = motion::offsetColor(o, p.preceding, p.succeeding, p.cold, p.warm);
    set(net, e + ".color", {c.r, c.g, c.b, c.a});
    set(net, e + ".thickness", motion::offsetThickness(o, p.thickness, p.falloff, p.falloffSucceeding));
    set(net, e + ".threshold", p.threshold);
    set(net, e + ".channel", p.channel);
    if (edgesTop.empty()) {
      edgesTop = e;
    } else {
      const std::string s = "stack_" + offsetId(o);
      add<Compositor>(net, s);
      net.connect(e + ".image", s + ".a");
      net.connect(edgesTop + ".image", s + ".b");
      edgesTop = s;
    }
  }
  add<Compositor>(net, "compose");
  const std::string current = "render_" + offsetId(0);
  if (p.mask) {
    set(net, "compose.mode", "mask");
    net.connect(current + ".image", "compose.a");
    if (!edgesTop.empty()) net.connect(edgesTop + ".image", "compose.b");
  } else {
    set(net, "compose.mode", "blend");
    if (!edgesTop.empty()) net.connect(edgesTop + ".image", "compose.a");
    net.connect(current + ".image", "compose.b");
  }
  return "compose";
}

}  // namespace voxflow::motion_test
