#include "perception/split_view/split_view.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "volume/raycaster/raycaster.h"
#include "voxflow/graph/event.h"
#include "voxflow/image/premultiply.h"

namespace voxflow {
namespace {

// The camera's up made orthogonal to its view direction.
glm::vec3 trueUp(const Camera& c) { return glm::normalize(glm::cross(c.right(), c.forward())); }

void fillRows(Image& img, int x0, int x1, int y0, int y1, glm::vec4 color) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, img.width() - 1), y1 = std::min(y1, img.height() - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) img.color(x, y) = color;
}

int pixelOf(float normalized, int extent) {
  const int p = static_cast<int>(std::floor(normalized * static_cast<float>(extent) + 1e-3f));
  return std::clamp(p, 0, std::max(extent - 1, 0));
}

}  // namespace

const ProcessorInfo SplitView::processorInfo{
    "SplitView", "Split View", "Image Operation",
    "Front view and a side view side by side with linked cameras; the side view shows only what lies "
    "behind the vertical plane through the eye and the cursor (computes the side camera and clip plane)."};

SplitView::SplitView() : SplitView(std::make_unique<RayCaster>()) {}

SplitView::SplitView(std::unique_ptr<Processor> sideRenderer) : CompositeProcessor(processorInfo) {
  Network& net = inner();
  net.add(std::move(sideRenderer), "side");
  addPort(frontIn_);
  exposeInport("volume", {"side.volume"}, "The volume the side view renders");
  addPort(imageOut_);
  exposeOutport("side", "side.image", "The clipped side view alone");
  addProperty(cursor_);
  addProperty(camera_);
  addProperty(sideCamera_);
  addProperty(sideClipPlane_);
  addProperty(crosshair_);
  addProperty(lineColor_);
  addProperty(lineThickness_);
  addProperty(separatorWidth_);
  addProperty(background_);
  for (Property* p : net.find("side")->properties())
    if (p->id() != "camera" && p->id() != "clip_enabled" && p->id() != "clip_plane") exposeInnerProperty("side." + p->id());
  for (const char* on : {"side.clip_enabled", "side.plane_highlight"})
    if (auto* p = dynamic_cast<BoolProperty*>(net.findProperty(on))) p->setDefaultValue(true);
  sideCamera_.setDerived();
  sideClipPlane_.setDerived();
  cursor_.document(
      "Where the cut is, in normalised front-view coordinates ((0,0) top-left, (1,1) bottom-right): the side view "
      "shows what lies behind the vertical plane through the eye and this point, and the horizontal line runs "
      "through its row. A mouse move over the front half sets it; headless: --set split.cursor=X,Y.",
      "fraction of the front view (0..1)");
  camera_.document(
      "The front camera: link it both ways to the front renderer's camera. The side camera follows it; mouse drags "
      "over the side half turn it too.");
  sideCamera_.document(
      "Derived (read-only, never saved): camera turned 90 degrees about its up axis through its centre, the eye on "
      "the front view's right; what the side view shows.");
  sideClipPlane_.document(
      "Derived (read-only, never saved) from camera and cursor: the cutting plane as a normal (x, y, z) pointing to "
      "the kept part and w = n . eye; the side view removes samples with dot(n, p) < w.",
      "mm (offset w)");
  crosshair_.document(
      "Draws a plain cross-hair through the cursor in the front view; off when a DepthCrosshair upstream draws one. "
      "The horizontal line through the side view is drawn either way.");
  lineColor_.document("Colour of the cross-hair and of its continuation through the side view (straight RGBA).");
  lineThickness_.document("Width of those lines.", "px");
  separatorWidth_.document("A dark gap between the two views, drawn over their edge pixels; 0 draws none.", "px");
  background_.document("What the side view is composited over (straight RGBA; default opaque black).");
}

Camera SplitView::sideCamera(const Camera& front) {
  Camera side = front;
  const glm::vec3 up = trueUp(front);
  // +90 deg about up takes the direction towards the eye (-forward) to
  // +right: the side eye stands on the front view's right.
  const glm::quat q = glm::angleAxis(glm::half_pi<float>(), up);
  side.eye = front.center + q * (front.eye - front.center);
  side.up = up;
  return side;
}

glm::vec4 SplitView::cuttingPlane(const Camera& front, glm::vec2 cursor, float aspect) {
  const glm::vec3 d = front.rayDirection(cursor, aspect);
  const glm::vec3 n = glm::normalize(glm::cross(trueUp(front), d));  // points to the view's left
  return glm::vec4(n, glm::dot(n, front.eye));
}

void SplitView::updateRequestedSizes() {
  const glm::ivec2 size = imageOut_.requestedSize();
  const int fw = frontWidth(size.x);
  frontIn_.setRequestedSize({fw, size.y});
  sideSize_ = {size.x - fw, size.y};
  if (fw > 0 && size.y > 0) frontAspect_ = static_cast<float>(fw) / static_cast<float>(size.y);
  CompositeProcessor::updateRequestedSizes();  // the side renderer inside
}

glm::ivec2 SplitView::innerRequestFor(const Outport& exposed) const {
  return glm::max(exposed.requestedSize(), sideSize_);
}

void SplitView::updateDerived() {
  sideCamera_.set(sideCamera(camera_.get()));
  sideClipPlane_.set(cuttingPlane(camera_.get(), cursor_.get(), frontAspect_));
  Network& net = inner();
  net.findProperty("side.camera")->copyValueFrom(sideCamera_);
  net.findProperty("side.clip_plane")->copyValueFrom(sideClipPlane_);
}

SplitView::View SplitView::viewAt(float x, int width) const {
  return x < static_cast<float>(frontWidth(width)) ? View::Front : View::Side;
}

void SplitView::handleEvent(Event& event) {
  auto* mouse = dynamic_cast<MouseEvent*>(&event);
  // Never offer mouse events to the own camera property: the front
  // renderer's trackball (reached through forwardEvent) turns the camera.
  if (!mouse) return Processor::handleEvent(event);
  using A = MouseEvent::Action;
  if (mouse->action() != A::Move || dragging_ || mouse->button() != MouseButton::None) return;
  const glm::ivec2 view = mouse->viewSize();
  const int fw = frontWidth(view.x);
  const glm::vec2 p = mouse->position();
  glm::vec2 c = cursor_.get();
  if (viewAt(p.x, view.x) == View::Front) c.x = p.x / static_cast<float>(std::max(fw, 1));
  c.y = p.y / static_cast<float>(std::max(view.y, 1));
  setCursor(glm::clamp(c, glm::vec2(0.0f), glm::vec2(1.0f)));
  event.markHandled();
}

void SplitView::forwardEvent(Event& event) {
  auto* mouse = dynamic_cast<MouseEvent*>(&event);
  if (!mouse) return Processor::forwardEvent(event);
  using A = MouseEvent::Action;
  const glm::ivec2 view = mouse->viewSize();
  const int fw = frontWidth(view.x);
  if (mouse->action() == A::Press) {
    dragging_ = true;
    dragView_ = viewAt(mouse->position().x, view.x);
  }
  const View target = dragging_ ? dragView_ : viewAt(mouse->position().x, view.x);
  if (mouse->action() == A::Release) dragging_ = false;
  if (target == View::Front) {
    // Upstream, in the front view's coordinates: the front renderer's
    // trackball (and a cross-hair on the way, which follows the mouse).
    mouse->setView(mouse->position(), {fw, view.y});
    forwardTo(frontIn_, event);
  } else {
    // In the side view: this processor's own camera, linked to the front
    // renderer's. (Sending it upstream would make a cross-hair in the front
    // path jump to where the mouse is in the side view.)
    mouse->setView(mouse->position() - glm::vec2(static_cast<float>(fw), 0.0f), {view.x - fw, view.y});
    camera_.handleEvent(event);
  }
}

void SplitView::process(EvaluationContext& ctx) {
  CompositeProcessor::process(ctx);  // renders the side view inside
  const auto front = frontIn_.data();
  const auto side = std::static_pointer_cast<const Image>(outport("side")->anyData());
  const int fw = front->width(), sw = side->width();
  const int h = std::max(front->height(), side->height());
  auto out = std::make_shared<Image>(fw + sw, h, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), 1.0f);
  const glm::vec2 range = front->depthRange();
  out->setDepthRange(range);
  for (int y = 0; y < front->height(); ++y)
    for (int x = 0; x < fw; ++x) {
      out->color(x, y) = front->color(x, y);
      out->depth(x, y) = front->depth(x, y);
    }
  const float span = range.y - range.x;
  const glm::vec4 background = premultiply(background_.get());
  for (int y = 0; y < side->height(); ++y)
    for (int x = 0; x < sw; ++x) {
      const glm::vec4& c = side->color(x, y);
      out->color(fw + x, y) = c + (1.0f - c.a) * background;
      const float d = side->depth(x, y);
      if (d < 1.0f && span > 0.0f)
        out->depth(fw + x, y) = std::clamp((side->worldDepth(d) - range.x) / span, 0.0f, 0.99999f);
    }

  const glm::vec4 line = premultiply(lineColor_.get());
  const int t = lineThickness_.get();
  const int cy = pixelOf(cursor_.get().y, h);
  const int y0 = cy - (t - 1) / 2, y1 = cy + t / 2;
  // The horizontal line continued through the side view.
  fillRows(*out, fw, fw + sw - 1, y0, y1, line);
  if (crosshair_.get() && fw > 0) {
    const int cx = pixelOf(cursor_.get().x, fw);
    fillRows(*out, 0, fw - 1, y0, y1, line);
    fillRows(*out, std::max(0, cx - (t - 1) / 2), std::min(fw - 1, cx + t / 2), 0, h - 1, line);
  }
  const int sep = separatorWidth_.get();
  if (sep > 0 && fw > 0 && sw > 0)
    fillRows(*out, fw - sep / 2, fw + (sep + 1) / 2 - 1, 0, h - 1, glm::vec4(0.15f, 0.15f, 0.15f, 1.0f));
  imageOut_.setData(out);
}

}  // namespace voxflow
