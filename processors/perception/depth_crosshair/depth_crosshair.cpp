#include "perception/depth_crosshair/depth_crosshair.h"

#include <algorithm>
#include <cmath>

#include "voxflow/graph/event.h"
#include "perception/depth_mapping.h"
#include "voxflow/image/premultiply.h"

namespace voxflow {

const ProcessorInfo DepthCrosshair::processorInfo{
    "DepthCrosshair", "Depth Cross-hair", "Image Operation",
    "A cross-hair cursor whose every pixel is coloured by the depth there (absolute or relative "
    "mapping); the rest of the image is untouched. Mouse moves set the cursor."};

DepthCrosshair::DepthCrosshair() : Processor(processorInfo) {
  addPort(imageIn_);
  addPort(imageOut_);
  addPort(depthsOut_);
  addProperty(position_);
  addProperty(thickness_);
  addProperty(mapping_);
  addProperty(tolerance_);
  addProperty(spread_);
  addProperty(gradient_);
  addProperty(customGradient_);
  addProperty(background_);
  addProperty(backgroundColor_);
  position_.document(
      "Where the cursor is, in normalised image coordinates: (0,0) the top-left corner, (1,1) the bottom-right, so a "
      "workspace shows the same spot at any size. A mouse move over the image sets it; headless: --set "
      "crosshair.position=X,Y.",
      "fraction of the image (0..1)");
  thickness_.document("Width of the horizontal and the vertical line, centred on the cursor pixel.", "px");
  mapping_.document(
      "absolute: the gradient position is the depth itself, so a colour always means the same depth; relative: the "
      "distinct depths under the lines share the gradient, nearest first, so that even close depths differ clearly "
      "(valid for this cursor position only).");
  tolerance_.document(
      "Depths closer than this count as one distinct depth (one vessel's surface): the groups of the relative "
      "mapping and of the legend's list.",
      "fraction of the depth range (0..1)");
  spread_.document(
      "Relative mapping: the part of its colour interval a distinct depth's own extent uses: 0 gives one colour per "
      "depth, 1 the whole interval (the far side of one vessel then meets the next one's colour).",
      "fraction of the interval (0..1)");
  gradient_.document(
      "The colour ramp, the nearest depth at its start: red-black (bright red near, black far), rainbow (red, green, "
      "yellow, blue) or custom_gradient.");
  customGradient_.document(
      "The ramp while gradient is custom: position 0 for the nearest depth, 1 for the farthest; its alpha is not "
      "used (the lines are opaque).");
  background_.document(
      "Cross-hair pixels where nothing was hit (depth 1): keep leaves them as they are, mark paints them "
      "background_color.");
  backgroundColor_.document("The colour of the marked background pixels of the lines (straight RGBA).");
}

int DepthCrosshair::pixelOf(float normalized, int extent) {
  // The small bias keeps k/extent in pixel k despite rounding (k/500*500).
  const int p = static_cast<int>(std::floor(normalized * static_cast<float>(extent) + 1e-3f));
  return std::clamp(p, 0, std::max(extent - 1, 0));
}

void DepthCrosshair::handleEvent(Event& event) {
  auto* mouse = dynamic_cast<MouseEvent*>(&event);
  if (!mouse) return Processor::handleEvent(event);
  using A = MouseEvent::Action;
  switch (mouse->action()) {
    case A::Press: dragging_ = true; break;
    case A::Release: dragging_ = false; break;
    case A::Move:
      position_.set(glm::clamp(mouse->normalizedPosition(), glm::vec2(0.0f), glm::vec2(1.0f)));
      // A hover is ours; a drag goes on to the camera upstream.
      if (!dragging_ && mouse->button() == MouseButton::None) event.markHandled();
      break;
    case A::Wheel: break;
  }
}

void DepthCrosshair::process(EvaluationContext&) {
  const auto in = imageIn_.data();
  auto out = std::make_shared<Image>(*in);
  auto readout = std::make_shared<CrosshairDepths>();
  const int w = in->width(), h = in->height();
  readout->imageSize = {w, h};
  readout->position = position_.get();
  readout->relative = mapping_.is("relative");
  readout->gradient =
      depth::gradientFunction(*depth::gradientFromName(gradient_.get()), customGradient_.get());
  readout->depthRangeMm = in->depthRange();
  if (in->empty()) {
    imageOut_.setData(out);
    depthsOut_.setData(readout);
    return;
  }

  const int cx = pixelOf(position_.get().x, w), cy = pixelOf(position_.get().y, h);
  readout->cursorPixel = {cx, cy};
  const int t = thickness_.get();
  const int r0 = std::max(0, cy - (t - 1) / 2), r1 = std::min(h - 1, cy + t / 2);
  const int c0 = std::max(0, cx - (t - 1) / 2), c1 = std::min(w - 1, cx + t / 2);
  // Every cross-hair pixel once: the row band, then the column band outside it.
  auto forEachPixel = [&](auto&& f) {
    for (int y = r0; y <= r1; ++y)
      for (int x = 0; x < w; ++x) f(x, y);
    for (int y = 0; y < h; ++y) {
      if (y >= r0 && y <= r1) continue;
      for (int x = c0; x <= c1; ++x) f(x, y);
    }
  };

  std::vector<float> depths;
  depths.reserve(static_cast<std::size_t>((r1 - r0 + 1) * w + (c1 - c0 + 1) * h));
  forEachPixel([&](int x, int y) { depths.push_back(in->depth(x, y)); });

  const float tolerance = tolerance_.get();
  depth::RelativeMapping relative;
  std::vector<depth::DepthGroup> groups;
  if (readout->relative) {
    relative = depth::RelativeMapping(depths, tolerance, spread_.get());
    groups = relative.groups();
  } else {
    groups = depth::groupDepths(depths, tolerance);
    for (auto& g : groups) {
      g.tStart = g.nearest;
      g.tEnd = g.farthest;
    }
  }
  auto gradientPosition = [&](float d) { return readout->relative ? relative.map(d) : std::clamp(d, 0.0f, 1.0f); };

  const bool mark = background_.is("mark");
  const glm::vec4 markColor = premultiply(backgroundColor_.get());
  forEachPixel([&](int x, int y) {
    const float d = in->depth(x, y);
    if (!(d < 1.0f)) {
      readout->backgroundPixels++;
      if (mark) out->color(x, y) = markColor;
      return;
    }
    out->color(x, y) = depth::gradientColor(readout->gradient, gradientPosition(d));
  });

  for (const auto& g : groups) {
    readout->bands.push_back({g.nearest, g.farthest, in->worldDepth(g.nearest), in->worldDepth(g.farthest), g.tStart,
                              g.tEnd, g.count});
  }
  readout->rowDepth.resize(static_cast<std::size_t>(w));
  readout->rowT.resize(static_cast<std::size_t>(w));
  for (int x = 0; x < w; ++x) {
    const float d = in->depth(x, cy);
    readout->rowDepth[x] = d;
    readout->rowT[x] = d < 1.0f ? gradientPosition(d) : 1.0f;
  }
  readout->columnDepth.resize(static_cast<std::size_t>(h));
  readout->columnT.resize(static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y) {
    const float d = in->depth(cx, y);
    readout->columnDepth[y] = d;
    readout->columnT[y] = d < 1.0f ? gradientPosition(d) : 1.0f;
  }
  imageOut_.setData(out);
  // How background pixels are drawn changes the image, not the depths: the
  // depths outport keeps its data, and what reads only it does not re-run.
  const auto modified = modifiedProperties();
  const bool depthsAffected =
      imageIn_.hasChanged() || !depthsOut_.hasData() ||
      std::any_of(modified.begin(), modified.end(),
                  [&](const Property* p) { return p != &background_ && p != &backgroundColor_; });
  if (depthsAffected) depthsOut_.setData(readout);
}

}  // namespace voxflow
