#include "network_view.h"

#include "voxflow/composite/composite.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "imgui_glm.h"
#include "shortcuts.h"
#include "ui_targets.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/ports/volume_sequence_port.h"

namespace voxflow::editor {
namespace {

constexpr float kNodeWidth = 184.0f;
constexpr float kNodeHeight = 66.0f;
constexpr float kPortSize = 11.0f;
const glm::vec3 kLinkColor{1.0f, 0.62f, 0.15f};

std::string formatTime(std::chrono::microseconds t) {
  char buf[32];
  const double ms = t.count() / 1000.0;
  if (ms >= 1000.0) std::snprintf(buf, sizeof buf, "%.2f s", ms / 1000.0);
  else std::snprintf(buf, sizeof buf, "%.1f ms", ms);
  return buf;
}

glm::vec2 bezierPoint(const glm::vec2 p[4], float t) {
  const float u = 1.0f - t;
  return u * u * u * p[0] + 3 * u * u * t * p[1] + 3 * u * t * t * p[2] + t * t * t * p[3];
}

void connectionCurve(glm::vec2 from, glm::vec2 to, float zoom, glm::vec2 out[4]) {
  const float d = std::max(40.0f * zoom, std::abs(to.y - from.y) * 0.5f);
  out[0] = from;
  out[1] = from + glm::vec2(0.0f, d);
  out[2] = to - glm::vec2(0.0f, d);
  out[3] = to;
}

float distanceToCurve(const glm::vec2 c[4], glm::vec2 p) {
  float best = 1e9f;
  glm::vec2 prev = c[0];
  for (int i = 1; i <= 24; ++i) {
    const glm::vec2 q = bezierPoint(c, i / 24.0f);
    const glm::vec2 d = q - prev;
    const float len2 = glm::dot(d, d);
    const float t = len2 > 0.0f ? glm::clamp(glm::dot(p - prev, d) / len2, 0.0f, 1.0f) : 0.0f;
    best = std::min(best, glm::length(p - (prev + t * d)));
    prev = q;
  }
  return best;
}

void dashedCurve(ImDrawList* dl, const glm::vec2 c[4], ImU32 color, float thickness) {
  constexpr int kSegments = 32;
  for (int i = 0; i < kSegments; i += 2)
    dl->AddLine(iv(bezierPoint(c, i / float(kSegments))), iv(bezierPoint(c, (i + 1) / float(kSegments))), color,
                thickness);
}

bool rectContains(glm::vec2 min, glm::vec2 max, glm::vec2 p) {
  return p.x >= min.x && p.y >= min.y && p.x <= max.x && p.y <= max.y;
}

std::string dataSummary(const Port& port) {
  const Outport* out = dynamic_cast<const Outport*>(&port);
  if (const auto* in = dynamic_cast<const Inport*>(&port); in && !in->connections().empty())
    out = in->connections().front();
  if (!out) return "";
  if (!out->hasData()) return "no data yet";
  if (out->dataType() == DataTraits<Image>::name()) {
    auto img = static_cast<const ImageOutport*>(out)->data();
    return "image " + std::to_string(img->width()) + " x " + std::to_string(img->height());
  }
  if (out->dataType() == DataTraits<Volume>::name()) {
    auto v = static_cast<const VolumeOutport*>(out)->data();
    const auto d = v->dimensions();
    char range[64];
    std::snprintf(range, sizeof range, ", values %g .. %g", v->valueRange().x, v->valueRange().y);
    return "volume " + std::to_string(d.x) + " x " + std::to_string(d.y) + " x " + std::to_string(d.z) + range;
  }
  if (out->dataType() == DataTraits<VolumeSequence>::name()) {
    auto s = static_cast<const VolumeSequenceOutport*>(out)->data();
    return std::to_string(s->size()) + " time step(s)";
  }
  return "has data";
}

}  // namespace

NetworkView::NetworkView(Document& document, EditorActions& actions, const ProcessorRegistry& registry,
                         Selection& selection, Log& log)
    : doc_(document), actions_(actions), registry_(registry), selection_(selection), log_(log) {}

glm::vec2 NetworkView::nodeSize() const { return glm::vec2(kNodeWidth, kNodeHeight) * zoom_; }

glm::vec2 NetworkView::inportPosition(const Processor& p, std::size_t i) const {
  const glm::vec2 min = toScreen(EditorActions::positionOf(p));
  const float n = static_cast<float>(p.inports().size());
  return {min.x + (i + 1) * nodeSize().x / (n + 1), min.y};
}

glm::vec2 NetworkView::outportPosition(const Processor& p, std::size_t i) const {
  const glm::vec2 min = toScreen(EditorActions::positionOf(p));
  const float n = static_cast<float>(p.outports().size());
  return {min.x + (i + 1) * nodeSize().x / (n + 1), min.y + nodeSize().y};
}

void NetworkView::tryAction(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    log_.error(e.what());
  } catch (...) {  // plugins are foreign code
    log_.error("the action failed with an exception that is not a std::exception");
  }
}

std::optional<glm::vec2> NetworkView::portPosition(const std::string& path, bool outport) const {
  if (outport) {
    Outport* o = doc_.edited().findOutport(path);
    if (!o) return std::nullopt;
    const auto& list = o->owner()->outports();
    return outportPosition(*o->owner(), std::find(list.begin(), list.end(), o) - list.begin());
  }
  Inport* i = doc_.edited().findInport(path);
  if (!i) return std::nullopt;
  const auto& list = i->owner()->inports();
  return inportPosition(*i->owner(), std::find(list.begin(), list.end(), i) - list.begin());
}

std::optional<glm::vec2> NetworkView::nodePosition(const std::string& id) const {
  Processor* p = doc_.edited().find(id);
  if (!p) return std::nullopt;
  return toScreen(EditorActions::positionOf(*p)) + glm::vec2(nodeSize().x * 0.5f, 10.0f * zoom_);
}

glm::vec2 NetworkView::emptyPointNear(glm::vec2 p) const {
  for (float r = 40.0f; r < 2000.0f; r += 20.0f)
    for (int a = 0; a < 16; ++a) {
      const float angle = a * 6.2831853f / 16.0f;
      const glm::vec2 q = p + r * glm::vec2(std::cos(angle), std::sin(angle));
      if (!rectContains(origin_ + glm::vec2(10.0f), origin_ + size_ - glm::vec2(10.0f), q)) continue;
      const Hover h = hitTest(q);
      if (!h.node && !h.inport && !h.outport && !h.connection && !h.link) return q;
    }
  return origin_ + glm::vec2(5.0f);
}

glm::vec2 NetworkView::dropOffset() { return {kNodeWidth * 0.5f, 10.0f}; }
glm::vec2 NetworkView::nodeExtent() { return {kNodeWidth, kNodeHeight}; }

glm::vec2 NetworkView::suggestPosition() {
  const glm::vec2 centre = toGraph(origin_ + size_ * 0.5f) - glm::vec2(kNodeWidth, kNodeHeight) * 0.5f;
  const glm::vec2 p = centre + glm::vec2(24.0f, 24.0f) * static_cast<float>(staggered_++ % 8);
  return glm::round(p);
}

void NetworkView::frameAll() {
  const auto& procs = doc_.edited().processors();
  zoom_ = 1.0f;
  if (procs.empty()) {
    pan_ = glm::vec2(0.0f);
    return;
  }
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (const auto& p : procs) {
    lo = glm::min(lo, EditorActions::positionOf(*p));
    hi = glm::max(hi, EditorActions::positionOf(*p) + glm::vec2(kNodeWidth, kNodeHeight));
  }
  if (size_.x > 0 && size_.y > 0) {
    const glm::vec2 extent = hi - lo + glm::vec2(80.0f);
    // Readable text bounds the zoom, not the size of the network.
    const float readable = std::min(1.0f, kMinFitTextPx / ImGui::GetFontSize());
    zoom_ = std::clamp(std::min(size_.x / extent.x, size_.y / extent.y), readable, 1.0f);
  }
  pan_ = -lo + glm::vec2(40.0f);
}

NetworkView::Hover NetworkView::hitTest(glm::vec2 mouse) const {
  Hover h;
  const auto& procs = doc_.edited().processors();
  const float portRadius = std::max(kPortSize * zoom_ * 0.5f + 3.0f, 6.0f);
  // Ports first (they sit on the node edges), topmost node first.
  for (auto it = procs.rbegin(); it != procs.rend(); ++it) {
    Processor& p = **it;
    for (std::size_t i = 0; i < p.inports().size(); ++i)
      if (glm::all(glm::lessThanEqual(glm::abs(mouse - inportPosition(p, i)), glm::vec2(portRadius)))) {
        h.inport = p.inports()[i];
        h.node = &p;
        return h;
      }
    for (std::size_t i = 0; i < p.outports().size(); ++i)
      if (glm::all(glm::lessThanEqual(glm::abs(mouse - outportPosition(p, i)), glm::vec2(portRadius)))) {
        h.outport = p.outports()[i];
        h.node = &p;
        return h;
      }
  }
  for (auto it = procs.rbegin(); it != procs.rend(); ++it) {
    const glm::vec2 min = toScreen(EditorActions::positionOf(**it));
    if (rectContains(min, min + nodeSize(), mouse)) {
      h.node = it->get();
      return h;
    }
  }
  if ((h.connection = connectionAt(mouse))) return h;
  for (const auto& l : doc_.edited().links()) {
    glm::vec2 curve[4];
    if (!linkCurve(l, curve)) continue;
    if (distanceToCurve(curve, mouse) < 5.0f) {
      h.link = l;
      return h;
    }
  }
  return h;
}

void NetworkView::wireCurve(const Connection& c, glm::vec2 (&curve)[4]) const {
  const auto& from = c.from->owner()->outports();
  const auto& to = c.to->owner()->inports();
  connectionCurve(outportPosition(*c.from->owner(), std::find(from.begin(), from.end(), c.from) - from.begin()),
                  inportPosition(*c.to->owner(), std::find(to.begin(), to.end(), c.to) - to.begin()), zoom_, curve);
}

std::optional<Connection> NetworkView::connectionAt(glm::vec2 mouse, const Processor* except) const {
  for (const auto& c : doc_.edited().connections()) {
    if (except && (c.from->owner() == except || c.to->owner() == except)) continue;
    glm::vec2 curve[4];
    wireCurve(c, curve);
    if (distanceToCurve(curve, mouse) < 5.0f) return c;
  }
  return std::nullopt;
}

std::optional<glm::vec2> NetworkView::wireMidpoint(const std::string& fromPath, const std::string& toPath) const {
  Outport* o = doc_.edited().findOutport(fromPath);
  Inport* i = doc_.edited().findInport(toPath);
  if (!o || !i || !doc_.edited().isConnected(*o, *i)) return std::nullopt;
  glm::vec2 c[4];
  wireCurve({o, i}, c);
  return 0.125f * c[0] + 0.375f * c[1] + 0.375f * c[2] + 0.125f * c[3];  // the bezier at t = 1/2
}

void NetworkView::insertOnWire(const std::string& id, glm::vec2 mouse) {
  // A node dropped on a wire goes into it, as in Inviwo; one that fits no
  // way stays where it was dropped and the log says why.
  const Processor* p = doc_.edited().find(id);
  if (!p) return;
  for (auto* in : p->inports())
    if (in->isConnected()) return;  // already wired: moving it only moves it
  for (auto* out : p->outports())
    if (!out->connections().empty()) return;
  if (auto c = connectionAt(mouse, p)) {
    const std::string from = c->from->path(), to = c->to->path();
    tryAction([&] { actions_.insertIntoConnection(id, from, to); });
  }
}

bool NetworkView::linkCurve(const PropertyLink& l, glm::vec2 (&curve)[4]) const {
  // From the right edge of one node to the right edge of the other, bulging
  // outwards, so links stay clear of the port connections on the left/bottom.
  Processor* a = doc_.edited().find(l.from.processor);
  Processor* b = doc_.edited().find(l.to.processor);
  if (!a || !b) return false;
  const glm::vec2 pa = toScreen(EditorActions::positionOf(*a)) + glm::vec2(nodeSize().x, nodeSize().y * 0.5f);
  const glm::vec2 pb = toScreen(EditorActions::positionOf(*b)) + glm::vec2(nodeSize().x, nodeSize().y * 0.5f);
  const float bulge = std::max(50.0f * zoom_, glm::length(pb - pa) * 0.3f);
  curve[0] = pa;
  curve[1] = pa + glm::vec2(bulge, 0);
  curve[2] = pb + glm::vec2(bulge, 0);
  curve[3] = pb;
  return true;
}

void NetworkView::drawGrid(ImDrawList* dl) const {
  const float step = 40.0f * zoom_;
  const ImU32 c = IM_COL32(255, 255, 255, 14);
  const glm::vec2 offset = glm::mod(pan_ * zoom_, glm::vec2(step));
  for (float x = offset.x; x < size_.x; x += step)
    dl->AddLine(iv(origin_ + glm::vec2(x, 0)), iv(origin_ + glm::vec2(x, size_.y)), c);
  for (float y = offset.y; y < size_.y; y += step)
    dl->AddLine(iv(origin_ + glm::vec2(0, y)), iv(origin_ + glm::vec2(size_.x, y)), c);
}

void NetworkView::drawConnections(ImDrawList* dl, const Hover& hover) const {
  for (const auto& c : doc_.edited().connections()) {
    if (drag_ == Drag::Reconnect && c.to->path() == dragOriginInport_ && c.from->path() == dragOutport_) continue;
    const auto& from = c.from->owner()->outports();
    const auto& to = c.to->owner()->inports();
    glm::vec2 curve[4];
    connectionCurve(outportPosition(*c.from->owner(), std::find(from.begin(), from.end(), c.from) - from.begin()),
                    inportPosition(*c.to->owner(), std::find(to.begin(), to.end(), c.to) - to.begin()), zoom_, curve);
    const bool hot = hover.connection && hover.connection->from == c.from && hover.connection->to == c.to;
    dl->AddBezierCubic(iv(curve[0]), iv(curve[1]), iv(curve[2]), iv(curve[3]), rgba(c.from->dataColor(), hot ? 1.0f : 0.8f),
                       (hot ? 4.0f : 2.5f) * std::max(zoom_, 0.6f));
  }
}

void NetworkView::drawLinks(ImDrawList* dl, const Hover& hover) const {
  for (const auto& l : doc_.edited().links()) {
    glm::vec2 curve[4];
    if (!linkCurve(l, curve)) continue;
    const bool hot = hover.link && *hover.link == l;
    dashedCurve(dl, curve, rgba(kLinkColor, hot ? 1.0f : 0.85f), hot ? 3.5f : 2.0f);
    // Arrow heads show the direction; a bidirectional link has two.
    auto arrow = [&](glm::vec2 tip, glm::vec2 from) {
      const glm::vec2 d = glm::normalize(tip - from) * 9.0f, n(-d.y, d.x);
      dl->AddTriangleFilled(iv(tip), iv(tip - d + n * 0.5f), iv(tip - d - n * 0.5f), rgba(kLinkColor));
    };
    arrow(curve[3], bezierPoint(curve, 0.92f));
    if (l.bidirectional) arrow(curve[0], bezierPoint(curve, 0.08f));
    if (hot) {
      ImGui::BeginTooltip();
      ImGui::Text("property link %s %s %s", l.from.toString().c_str(), l.bidirectional ? "<->" : "->",
                  l.to.toString().c_str());
      ImGui::TextDisabled("right-click to remove");
      ImGui::EndTooltip();
    }
  }
}

void NetworkView::drawNode(ImDrawList* dl, Processor& p, bool hovered) const {
  const glm::vec2 min = toScreen(EditorActions::positionOf(p)), max = min + nodeSize();
  const bool selected = selection_.contains(p.id());
  const auto status = p.status();
  const float r = 5.0f * zoom_;
  dl->AddRectFilled(iv(min), iv(max), IM_COL32(52, 56, 66, 245), r);
  const float titleH = 20.0f * zoom_;
  dl->AddRectFilled(iv(min), iv(glm::vec2(max.x, min.y + titleH)),
                    p.isSink() ? IM_COL32(70, 92, 120, 255) : IM_COL32(72, 78, 94, 255), r,
                    ImDrawFlags_RoundCornersTop);
  const ImU32 border = selected ? IM_COL32(255, 230, 120, 255) : hovered ? IM_COL32(200, 200, 210, 255)
                                                                         : IM_COL32(25, 25, 30, 255);
  dl->AddRect(iv(min), iv(max), border, r, 0, selected ? 2.5f : 1.5f);

  ImFont* font = ImGui::GetFont();
  const float fs = ImGui::GetFontSize() * zoom_;
  nodeTextPx_ = fs < 5.0f ? 0.0f : fs;
  if (fs < 5.0f) return;
  const ImVec4 clip(min.x + 2, min.y, max.x - 2, max.y);
  const float pad = 6.0f * zoom_;
  dl->AddText(font, fs, iv(min + glm::vec2(pad, (titleH - fs) * 0.5f)), IM_COL32(245, 245, 245, 255),
              p.id().c_str(), nullptr, 0.0f, &clip);
  if (p.stats().runCount > 0) {
    const std::string t = formatTime(p.stats().lastRunTime);
    const float w = font->CalcTextSizeA(fs, 1e9f, 0.0f, t.c_str()).x;
    dl->AddText(font, fs, iv(glm::vec2(max.x - pad - w, min.y + (titleH - fs) * 0.5f)), IM_COL32(170, 220, 170, 255),
                t.c_str(), nullptr, 0.0f, &clip);
  }
  const float line = fs + 3.0f * zoom_;
  dl->AddText(font, fs, iv(min + glm::vec2(pad, titleH + 4.0f * zoom_)), IM_COL32(180, 185, 195, 255),
              p.info().displayName.c_str(), nullptr, 0.0f, &clip);
  ImU32 statusColor = IM_COL32(110, 210, 110, 255);
  if (status.kind() == ProcessorStatus::Kind::NotReady) statusColor = IM_COL32(235, 190, 80, 255);
  if (status.isError()) statusColor = IM_COL32(240, 90, 80, 255);
  if (status.isWorking()) {
    // A progress bar along the node's foot (work split across frames).
    statusColor = IM_COL32(110, 170, 250, 255);
    const float h = 4.0f * zoom_;
    const glm::vec2 a(min.x + pad, max.y - pad * 0.5f - h), b(max.x - pad, max.y - pad * 0.5f);
    dl->AddRectFilled(iv(a), iv(b), IM_COL32(30, 34, 42, 255));
    dl->AddRectFilled(iv(a), iv(glm::vec2(a.x + (b.x - a.x) * status.fraction(), b.y)), statusColor);
  }
  const glm::vec2 dot = min + glm::vec2(pad + 3.0f * zoom_, titleH + 4.0f * zoom_ + line + fs * 0.5f);
  dl->AddCircleFilled(iv(dot), 3.5f * zoom_, statusColor);
  const std::string text = status.toString();
  dl->AddText(font, fs, iv(min + glm::vec2(pad + 10.0f * zoom_, titleH + 4.0f * zoom_ + line)), statusColor,
              text.c_str(), nullptr, 0.0f, &clip);
}

void NetworkView::drawPorts(ImDrawList* dl, const Hover& hover) const {
  Outport* dragFrom = (drag_ == Drag::Connect || drag_ == Drag::Reconnect) ? doc_.edited().findOutport(dragOutport_)
                                                                           : nullptr;
  const float s = std::max(kPortSize * zoom_, 6.0f) * 0.5f;
  for (const auto& pp : doc_.edited().processors()) {
    Processor& p = *pp;
    for (std::size_t i = 0; i < p.inports().size(); ++i) {
      Inport* in = p.inports()[i];
      const glm::vec2 c = inportPosition(p, i);
      ImU32 fill = rgba(in->dataColor(), in->isConnected() ? 1.0f : 0.55f);
      dl->AddRectFilled(iv(c - glm::vec2(s)), iv(c + glm::vec2(s)), fill);
      ImU32 border = in->isOptional() ? IM_COL32(150, 150, 150, 255) : IM_COL32(20, 20, 20, 255);
      float thick = 1.0f;
      if (dragFrom) {
        // While dragging a connection, inports say whether they would take it.
        const bool ok = !doc_.edited().whyNotConnectable(*dragFrom, *in);
        border = ok ? IM_COL32(120, 255, 120, 255) : IM_COL32(255, 80, 80, 200);
        thick = 2.0f;
      }
      if (hover.inport == in) thick = 3.0f;
      dl->AddRect(iv(c - glm::vec2(s)), iv(c + glm::vec2(s)), border, 0.0f, 0, thick);
      if (in->isMulti()) dl->AddLine(iv(c - glm::vec2(s, 0)), iv(c + glm::vec2(s, 0)), IM_COL32(20, 20, 20, 255));
    }
    for (std::size_t i = 0; i < p.outports().size(); ++i) {
      Outport* out = p.outports()[i];
      const glm::vec2 c = outportPosition(p, i);
      dl->AddRectFilled(iv(c - glm::vec2(s)), iv(c + glm::vec2(s)), rgba(out->dataColor()));
      dl->AddRect(iv(c - glm::vec2(s)), iv(c + glm::vec2(s)), IM_COL32(20, 20, 20, 255), 0.0f, 0,
                  hover.outport == out ? 3.0f : 1.0f);
    }
  }
}

void NetworkView::portTooltip(const Port& port) const {
  ImGui::BeginTooltip();
  const bool isIn = dynamic_cast<const Inport*>(&port) != nullptr;
  ImGui::Text("%s %s (%s)", isIn ? "inport" : "outport", port.path().c_str(), std::string(port.dataType()).c_str());
  if (!port.description().empty()) ImGui::TextUnformatted(port.description().c_str());
  if (const auto* in = dynamic_cast<const Inport*>(&port)) {
    if (in->isOptional()) ImGui::TextDisabled("optional");
    if (in->isMulti()) ImGui::TextDisabled("takes several connections");
    for (auto* o : in->connections()) ImGui::Text("from %s", o->path().c_str());
    if (in->isConnected()) ImGui::TextDisabled("drag off to disconnect");
  } else if (const auto* out = dynamic_cast<const Outport*>(&port)) {
    for (auto* i : out->connections()) ImGui::Text("to %s", i->path().c_str());
    ImGui::TextDisabled("drag to an inport to connect");
  }
  const std::string summary = dataSummary(port);
  if (!summary.empty()) ImGui::Text("data: %s", summary.c_str());
  ImGui::EndTooltip();
}

void NetworkView::draw() {
  if (generation_ != doc_.generation()) {
    generation_ = doc_.generation();
    drag_ = Drag::None;
    size_ = gv(ImGui::GetContentRegionAvail());
    frameAll();
  }
  // Inside a composite: where we are, and the way back up.
  if (!doc_.editedPath().empty()) {
    if (ImGui::SmallButton("Up")) {
      doc_.leave();
      selection_.clear();
    }
    ImGui::SameLine();
    std::string where = "workspace";
    for (const auto& id : doc_.editedPath()) where += " / " + id;
    ImGui::TextDisabled("inside %s (its inports and outports are the in-* and out-* nodes)", where.c_str());
  }
  origin_ = gv(ImGui::GetCursorScreenPos());
  size_ = glm::max(gv(ImGui::GetContentRegionAvail()), glm::vec2(50.0f));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(iv(origin_), iv(origin_ + size_), IM_COL32(30, 32, 38, 255));
  dl->PushClipRect(iv(origin_), iv(origin_ + size_), true);

  ImGui::InvisibleButton("network_canvas", iv(size_),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  uiTargets().recordLastItem("network");
  if (ImGui::BeginDragDropTarget()) {
    if (const ImGuiPayload* payload = ImGui::AcceptDragDropPayload(kProcessorPayload)) {
      const std::string type(static_cast<const char*>(payload->Data), payload->DataSize);
      const glm::vec2 at = glm::round(toGraph(gv(ImGui::GetMousePos())) - dropOffset());
      std::string added;
      tryAction([&] { added = actions_.addProcessor(type, {}, at).id(); });
      if (!added.empty()) {
        selection_.set(added);
        insertOnWire(added, gv(ImGui::GetMousePos()));
      }
    }
    ImGui::EndDragDropTarget();
  }

  const glm::vec2 mouse = gv(ImGui::GetMousePos());
  Hover hover = (hovered || drag_ != Drag::None) ? hitTest(mouse) : Hover{};

  drawGrid(dl);
  drawConnections(dl, hover);
  for (const auto& p : doc_.edited().processors()) drawNode(dl, *p, hover.node == p.get());
  drawLinks(dl, hovered && drag_ == Drag::None ? hover : Hover{});
  drawPorts(dl, hover);

  // The connection being dragged, and why it would be refused.
  if (drag_ == Drag::Connect || drag_ == Drag::Reconnect) {
    if (Outport* from = doc_.edited().findOutport(dragOutport_)) {
      const auto& outs = from->owner()->outports();
      const glm::vec2 start =
          outportPosition(*from->owner(), std::find(outs.begin(), outs.end(), from) - outs.begin());
      glm::vec2 end = mouse;
      std::optional<std::string> why;
      if (hover.inport) {
        const auto& ins = hover.inport->owner()->inports();
        end = inportPosition(*hover.inport->owner(), std::find(ins.begin(), ins.end(), hover.inport) - ins.begin());
        if (hover.inport->path() != dragOriginInport_) why = doc_.edited().whyNotConnectable(*from, *hover.inport);
      }
      glm::vec2 curve[4];
      connectionCurve(start, end, zoom_, curve);
      dl->AddBezierCubic(iv(curve[0]), iv(curve[1]), iv(curve[2]), iv(curve[3]),
                         why ? IM_COL32(255, 80, 80, 255) : rgba(from->dataColor()), 3.0f);
      if (why) {
        ImGui::BeginTooltip();
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 140, 120, 255));
        ImGui::PushTextWrapPos(420.0f);
        ImGui::TextUnformatted(why->c_str());
        ImGui::PopTextWrapPos();
        ImGui::PopStyleColor();
        ImGui::EndTooltip();
      } else if (!hover.inport && drag_ == Drag::Reconnect) {
        ImGui::SetTooltip("release to disconnect %s", dragOutport_.c_str());
      }
    } else {
      drag_ = Drag::None;
    }
  }
  if (drag_ == Drag::Select) {
    dl->AddRectFilled(iv(dragStart_), iv(mouse), IM_COL32(120, 160, 255, 40));
    dl->AddRect(iv(dragStart_), iv(mouse), IM_COL32(120, 160, 255, 200));
  }
  if (doc_.edited().processors().empty())
    dl->AddText(iv(origin_ + glm::vec2(20.0f, 20.0f)), IM_COL32(150, 150, 160, 255),
                "Empty workspace: drag a processor here from the list on the left, or double-click one.");
  dl->PopClipRect();

  if (hovered && drag_ == Drag::None) {
    if (hover.inport) portTooltip(*hover.inport);
    else if (hover.outport) portTooltip(*hover.outport);
    else if (hover.node) {
      ImGui::BeginTooltip();
      ImGui::Text("%s (%s)", hover.node->id().c_str(), hover.node->info().type.c_str());
      ImGui::PushTextWrapPos(420.0f);
      ImGui::TextDisabled("%s", hover.node->info().description.c_str());
      ImGui::Text("status: %s", hover.node->status().toString().c_str());
      ImGui::Text("runs: %llu, last %s", static_cast<unsigned long long>(hover.node->stats().runCount),
                  formatTime(hover.node->stats().lastRunTime).c_str());
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    } else if (hover.connection) {
      ImGui::SetTooltip("%s -> %s\nright-click to remove", hover.connection->from->path().c_str(),
                        hover.connection->to->path().c_str());
    }
  }

  if (hovered || drag_ != Drag::None) handleMouse(hover, hovered);
  contextMenus();

  // Keyboard: the view's own shortcuts (shortcuts.h: Delete removes the
  // selection, F frames everything); the others are the editor's.
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows) && !io.WantTextInput)
    for (const auto& s : shortcutTable()) {
      if (!s.networkView || !pressed(s)) continue;
      if (s.command == Command::Delete && !selection_.empty()) {
        const auto ids = selection_.ids();
        selection_.clear();
        tryAction([&] { actions_.removeProcessors(ids); });
      }
      if (s.command == Command::FrameAll) frameAll();
    }
}

void NetworkView::handleMouse(const Hover& hover, bool hovered) {
  ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 mouse = gv(io.MousePos);

  if (hovered && io.MouseWheel != 0.0f && drag_ == Drag::None) {
    const glm::vec2 g = toGraph(mouse);
    zoom_ = std::clamp(zoom_ * std::pow(1.12f, io.MouseWheel), 0.25f, 2.5f);
    pan_ = (mouse - origin_) / zoom_ - g;
  }

  if (drag_ == Drag::None && hovered) {
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      dragStart_ = mouse;
      moved_ = false;
      if (hover.outport) {
        drag_ = Drag::Connect;
        dragOutport_ = hover.outport->path();
        dragOriginInport_.clear();
      } else if (hover.inport && hover.inport->isConnected()) {
        drag_ = Drag::Reconnect;
        dragOutport_ = hover.inport->connections().back()->path();
        dragOriginInport_ = hover.inport->path();
      } else if (hover.node) {
        const std::string& id = hover.node->id();
        if (io.KeyCtrl || io.KeyShift) selection_.toggle(id);
        else if (!selection_.contains(id)) selection_.set(id);
        else selection_.add(id);  // makes it the primary one
        drag_ = Drag::Nodes;
        grabGraph_ = toGraph(mouse);
        dragStartPositions_.clear();
        for (const auto& sid : selection_.ids())
          if (Processor* p = doc_.edited().find(sid)) dragStartPositions_.emplace_back(sid, EditorActions::positionOf(*p));
      } else {
        if (!io.KeyCtrl && !io.KeyShift) selection_.clear();
        drag_ = Drag::Select;
      }
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
      drag_ = Drag::Pan;
    } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 4.0f) && !hover.node) {
      drag_ = Drag::Pan;
    } else if (ImGui::IsMouseReleased(ImGuiMouseButton_Right)) {
      menuNode_.clear();
      menuConnection_.reset();
      menuLink_.reset();
      menuGraphPos_ = glm::round(toGraph(mouse));
      if (hover.node) {
        menuNode_ = hover.node->id();
        if (!selection_.contains(menuNode_)) selection_.set(menuNode_);
        ImGui::OpenPopup("node_menu");
      } else if (hover.connection) {
        menuConnection_ = hover.connection;
        ImGui::OpenPopup("connection_menu");
      } else if (hover.link) {
        menuLink_ = hover.link;
        ImGui::OpenPopup("link_menu");
      } else {
        ImGui::OpenPopup("background_menu");
      }
    }
    return;
  }

  switch (drag_) {
    case Drag::Nodes:
      if (glm::length(mouse - dragStart_) > 2.0f) moved_ = true;
      if (moved_) {
        const glm::vec2 delta = toGraph(mouse) - grabGraph_;
        for (const auto& [id, start] : dragStartPositions_)
          if (doc_.edited().find(id)) actions_.moveProcessor(id, glm::round(start + delta));
      }
      break;
    case Drag::Pan:
      pan_ += gv(io.MouseDelta) / zoom_;
      break;
    default:
      break;
  }
  const bool released = (drag_ == Drag::Pan) ? !ImGui::IsMouseDown(ImGuiMouseButton_Middle) &&
                                                   !ImGui::IsMouseDown(ImGuiMouseButton_Right)
                                             : !ImGui::IsMouseDown(ImGuiMouseButton_Left);
  if (released) finishDrag(hover);
}

void NetworkView::finishDrag(const Hover& hover) {
  const Drag drag = drag_;
  drag_ = Drag::None;
  const glm::vec2 mouse = gv(ImGui::GetIO().MousePos);
  switch (drag) {
    case Drag::Nodes:
      if (moved_ && dragStartPositions_.size() == 1) insertOnWire(dragStartPositions_.front().first, mouse);
      break;
    case Drag::Connect:
      if (hover.inport) {
        Outport* from = doc_.edited().findOutport(dragOutport_);
        if (from) tryAction([&] { actions_.connect(*from, *hover.inport); });
      }
      break;
    case Drag::Reconnect: {
      Outport* from = doc_.edited().findOutport(dragOutport_);
      Inport* origin = doc_.edited().findInport(dragOriginInport_);
      if (!from || !origin) break;
      if (hover.inport == origin) break;  // put back where it was
      if (hover.inport) {
        if (auto why = doc_.edited().whyNotConnectable(*from, *hover.inport)) {
          log_.error(*why);
          break;
        }
        tryAction([&] {
          actions_.disconnect(*from, *origin);
          actions_.connect(*from, *hover.inport);
        });
      } else {
        tryAction([&] { actions_.disconnect(*from, *origin); });
      }
      break;
    }
    case Drag::Select: {
      const glm::vec2 lo = glm::min(dragStart_, mouse), hi = glm::max(dragStart_, mouse);
      for (const auto& p : doc_.edited().processors()) {
        const glm::vec2 min = toScreen(EditorActions::positionOf(*p)), max = min + nodeSize();
        if (min.x <= hi.x && max.x >= lo.x && min.y <= hi.y && max.y >= lo.y) selection_.add(p->id());
      }
      break;
    }
    default:
      break;
  }
}

void NetworkView::linkMenu(Processor& p) {
  // Link one of this processor's properties to a linkable property elsewhere.
  for (Property* mine : p.properties()) {
    std::vector<std::pair<Processor*, Property*>> targets;
    for (const auto& other : doc_.edited().processors()) {
      if (other.get() == &p) continue;
      for (Property* theirs : other->properties())
        if (mine->canLinkTo(*theirs)) targets.emplace_back(other.get(), theirs);
    }
    if (targets.empty()) continue;
    if (ImGui::BeginMenu(mine->displayName().c_str())) {
      for (auto& [other, theirs] : targets) {
        const std::string to = other->id() + "." + theirs->id();
        if (ImGui::BeginMenu(to.c_str())) {
          const std::string from = p.id() + "." + mine->id();
          if (ImGui::MenuItem("both ways")) tryAction([&] { actions_.addLink(from, to, true); });
          if (ImGui::MenuItem(("from " + from + " to " + to).c_str())) tryAction([&] { actions_.addLink(from, to, false); });
          if (ImGui::MenuItem(("from " + to + " to " + from).c_str())) tryAction([&] { actions_.addLink(to, from, false); });
          ImGui::EndMenu();
        }
      }
      ImGui::EndMenu();
    }
  }
}

void NetworkView::contextMenus() {
  if (ImGui::BeginPopup("node_menu")) {
    if (Processor* p = doc_.edited().find(menuNode_)) {
      ImGui::TextDisabled("%s (%s)", p->id().c_str(), p->info().type.c_str());
      ImGui::Separator();
      if (ImGui::BeginMenu("Link property")) {
        linkMenu(*p);
        ImGui::EndMenu();
      }
      std::vector<PropertyLink> mine;
      for (const auto& l : doc_.edited().links())
        if (l.from.processor == p->id() || l.to.processor == p->id()) mine.push_back(l);
      if (ImGui::BeginMenu("Remove link", !mine.empty())) {
        for (const auto& l : mine)
          if (ImGui::MenuItem((l.from.toString() + (l.bidirectional ? " <-> " : " -> ") + l.to.toString()).c_str()))
            tryAction([&] { actions_.removeLink(l); });
        ImGui::EndMenu();
      }
      std::vector<Connection> conns;
      for (const auto& c : doc_.edited().connections())
        if (c.from->owner() == p || c.to->owner() == p) conns.push_back(c);
      if (ImGui::BeginMenu("Disconnect", !conns.empty())) {
        for (const auto& c : conns)
          if (ImGui::MenuItem((c.from->path() + " -> " + c.to->path()).c_str()))
            tryAction([&] { actions_.disconnect(*c.from, *c.to); });
        ImGui::EndMenu();
      }
      ImGui::Separator();
      // Composites: a selection becomes one node, and a Composite comes apart.
      const auto groupIds = selection_.ids().size() > 1 ? selection_.ids() : std::vector<std::string>{p->id()};
      if (ImGui::MenuItem(("Group " + std::to_string(groupIds.size()) + " into a composite").c_str(), keysOf(Command::Group)))
        tryAction([&] {
          const std::string id = actions_.group(groupIds);
          selection_.set(id);
        });
      if (dynamic_cast<Composite*>(p)) {
        if (ImGui::MenuItem("Ungroup")) {
          selection_.clear();
          tryAction([&] { actions_.ungroup(p->id()); });
        }
        if (ImGui::MenuItem("Open (edit its inside)")) {
          const std::string id = p->id();
          selection_.clear();
          tryAction([&] { doc_.enter(id); });
        }
        if (ImGui::MenuItem("Save as a processor type..."))
          saveCompositeRequest_ = p->id();
      }
      ImGui::Separator();
      const std::string label = selection_.ids().size() > 1
                                    ? "Delete " + std::to_string(selection_.ids().size()) + " processors"
                                    : "Delete";
      if (ImGui::MenuItem(label.c_str(), "Del")) {
        const auto ids = selection_.ids().empty() ? std::vector<std::string>{p->id()} : selection_.ids();
        selection_.clear();
        tryAction([&] { actions_.removeProcessors(ids); });
      }
    }
    ImGui::EndPopup();
  }
  if (ImGui::BeginPopup("connection_menu")) {
    if (menuConnection_) {
      Outport* from = doc_.edited().findOutport(menuConnection_->from->path());
      Inport* to = doc_.edited().findInport(menuConnection_->to->path());
      if (from && to) {
        ImGui::TextDisabled("%s -> %s", from->path().c_str(), to->path().c_str());
        if (ImGui::MenuItem("Remove connection")) tryAction([&] { actions_.disconnect(*from, *to); });
      }
    }
    ImGui::EndPopup();
  }
  if (ImGui::BeginPopup("link_menu")) {
    if (menuLink_) {
      ImGui::TextDisabled("%s -> %s", menuLink_->from.toString().c_str(), menuLink_->to.toString().c_str());
      if (ImGui::MenuItem("Remove link")) tryAction([&] { actions_.removeLink(*menuLink_); });
    }
    ImGui::EndPopup();
  }
  if (ImGui::BeginPopup("background_menu")) {
    if (ImGui::BeginMenu("Add processor")) {
      std::map<std::string, std::vector<const RegisteredProcessor*>> byCategory;
      for (auto* r : registry_.all()) byCategory[r->info->category].push_back(r);
      for (auto& [category, list] : byCategory) {
        if (ImGui::BeginMenu(category.empty() ? "Other" : category.c_str())) {
          for (auto* r : list)
            if (ImGui::MenuItem(r->info->displayName.c_str()))
              tryAction([&] { selection_.set(actions_.addProcessor(r->info->type, {}, menuGraphPos_).id()); });
          ImGui::EndMenu();
        }
      }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Frame all", "F")) frameAll();
    if (ImGui::MenuItem("Select all", keysOf(Command::SelectAll)))
      for (const auto& p : doc_.edited().processors()) selection_.add(p->id());
    ImGui::EndPopup();
  }
}

}  // namespace voxflow::editor
