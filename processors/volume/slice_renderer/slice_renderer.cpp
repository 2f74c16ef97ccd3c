#include "volume/slice_renderer/slice_renderer.h"

#include <algorithm>
#include <cmath>

#include "voxflow/graph/event.h"
#include "voxflow/image/premultiply.h"

namespace voxflow {
namespace {

// The grid axes (0 = x, 1 = y, 2 = z) along the image's columns and rows
// and across the slice; rows run downwards, so "up" axes are flipped.
struct Frame {
  int u, v, w;
};
Frame frameOf(SliceSettings::Axis a) {
  switch (a) {
    case SliceSettings::Axis::Axial: return {0, 1, 2};
    case SliceSettings::Axis::Coronal: return {0, 2, 1};
    case SliceSettings::Axis::Sagittal: return {1, 2, 0};
  }
  return {0, 1, 2};
}

}  // namespace

int sliceIndex(const Volume& volume, const SliceSettings& s) {
  const int n = volume.dimensions()[frameOf(s.axis).w];
  if (s.slice >= 0) return std::clamp(s.slice, 0, n - 1);
  return std::clamp(static_cast<int>(std::floor(s.position * n)), 0, n - 1);
}

namespace {

// Where the shown region of the slice lies in an image: one rule for the
// picture and for mapping the mouse back onto the slice.
struct SliceLayout {
  glm::ivec2 size;
  glm::vec2 r0, span;   // the region shown, normalised slice coordinates (u right, v up)
  glm::vec2 origin, rect;  // its rectangle in the image, pixels
};

SliceLayout layoutOf(const Volume& volume, const SliceSettings& s, glm::ivec2 size) {
  const Frame f = frameOf(s.axis);
  const glm::ivec3 dims = volume.dimensions();
  const int nu = dims[f.u], nv = dims[f.v];
  if (size.x <= 0 || size.y <= 0) size = {nu, nv};
  // The region of the slice shown (normalised, u right, v up), at least a voxel.
  glm::vec2 r0(s.region.x, s.region.y), r1(s.region.z, s.region.w);
  r0 = glm::clamp(glm::min(r0, r1), 0.0f, 1.0f);
  r1 = glm::clamp(glm::max(glm::vec2(s.region.x, s.region.y), r1), 0.0f, 1.0f);
  r1 = glm::max(r1, r0 + glm::vec2(1.0f / nu, 1.0f / nv));
  const glm::vec2 span = r1 - r0;
  // The region's rectangle in the image (pixels), fitted and centred.
  glm::vec2 physical = glm::vec2(volume.worldExtent()[f.u], volume.worldExtent()[f.v]) * span;
  if (!s.keepAspect || !(physical.x > 0.0f && physical.y > 0.0f)) physical = glm::vec2(size);
  const float fit = std::min(size.x / physical.x, size.y / physical.y);
  const glm::vec2 rect = physical * fit;
  return {size, r0, span, (glm::vec2(size) - rect) * 0.5f, rect};
}

}  // namespace

glm::vec3 modelPointAt(const Volume& volume, const SliceSettings& s, glm::ivec2 size, glm::vec2 pixel) {
  const Frame f = frameOf(s.axis);
  const SliceLayout l = layoutOf(volume, s, size);
  const glm::vec2 t = glm::clamp((pixel - l.origin) / l.rect, glm::vec2(0.0f), glm::vec2(1.0f));
  glm::vec3 m(0.0f);
  m[f.u] = l.r0.x + t.x * l.span.x;
  m[f.v] = l.r0.y + (1.0f - t.y) * l.span.y;  // rows run down, v up
  m[f.w] = (sliceIndex(volume, s) + 0.5f) / static_cast<float>(volume.dimensions()[f.w]);
  return m;
}

glm::vec2 pixelAt(const Volume& volume, const SliceSettings& s, glm::ivec2 size, glm::vec3 model) {
  const Frame f = frameOf(s.axis);
  const SliceLayout l = layoutOf(volume, s, size);
  const glm::vec2 t((model[f.u] - l.r0.x) / l.span.x, 1.0f - (model[f.v] - l.r0.y) / l.span.y);
  return l.origin + t * l.rect;
}

int sliceUAxis(SliceSettings::Axis axis) { return frameOf(axis).u; }
int sliceVAxis(SliceSettings::Axis axis) { return frameOf(axis).v; }

Image renderSlice(const Volume& volume, const SliceSettings& s, glm::ivec2 size) {
  const Frame f = frameOf(s.axis);
  const glm::ivec3 dims = volume.dimensions();
  const int nu = dims[f.u], nv = dims[f.v];
  const SliceLayout layout = layoutOf(volume, s, size);
  size = layout.size;
  Image out(size.x, size.y);
  const float extentW = volume.worldExtent()[f.w];
  out.setDepthRange({0.0f, extentW > 0.0f ? extentW : 1.0f});
  const int k = sliceIndex(volume, s);
  const float depth = (k + 0.5f) / static_cast<float>(dims[f.w]);
  const glm::vec2 r0 = layout.r0, span = layout.span, rect = layout.rect, origin = layout.origin;

  // Lookup table of the transfer function: 1024 entries is finer than
  // uint8/uint16 data needs for this purpose and keeps the loop cheap.
  const std::vector<glm::vec4> lut = s.transferFunction.sample(1024);
  auto classify = [&](float value) {
    const int i = std::clamp(static_cast<int>(std::lround(value * 1023.0f)), 0, 1023);
    return premultiply(lut[i]);
  };
  // The slice's normalised values once (valueAt checks every index).
  std::vector<float> plane(static_cast<std::size_t>(nu) * nv);
  for (int iv = 0; iv < nv; ++iv)
    for (int iu = 0; iu < nu; ++iu) {
      glm::ivec3 p;
      p[f.u] = iu;
      p[f.v] = iv;
      p[f.w] = k;
      plane[static_cast<std::size_t>(iv) * nu + iu] = volume.normalizedAt(p.x, p.y, p.z);
    }
  auto voxel = [&](int iu, int iv) {
    return plane[static_cast<std::size_t>(std::clamp(iv, 0, nv - 1)) * nu + std::clamp(iu, 0, nu - 1)];
  };
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const glm::vec2 t = (glm::vec2(x + 0.5f, y + 0.5f) - origin) / rect;  // [0,1]^2 over the region
      if (t.x < 0.0f || t.y < 0.0f || t.x >= 1.0f || t.y >= 1.0f) continue;
      // Normalised slice coordinates (v up), then grid coordinates (voxel
      // centres at i + 0.5).
      const float su = r0.x + t.x * span.x, sv = r0.y + (1.0f - t.y) * span.y;
      const float gu = su * nu - 0.5f, gv = sv * nv - 0.5f;
      float value;
      if (s.linear) {
        const int u0 = static_cast<int>(std::floor(gu)), v0 = static_cast<int>(std::floor(gv));
        const float fu = gu - u0, fv = gv - v0;
        value = (1 - fu) * (1 - fv) * voxel(u0, v0) + fu * (1 - fv) * voxel(u0 + 1, v0) +
                (1 - fu) * fv * voxel(u0, v0 + 1) + fu * fv * voxel(u0 + 1, v0 + 1);
      } else {
        value = voxel(static_cast<int>(std::floor(gu + 0.5f)), static_cast<int>(std::floor(gv + 0.5f)));
      }
      const glm::vec4 c = classify(value);
      out.color(x, y) = c;
      if (c.a > 0.0f) out.depth(x, y) = depth;
    }
  return out;
}

const ProcessorInfo SliceRenderer::processorInfo{
    "SliceRenderer", "Slice Renderer", "Rendering",
    "Renders one axial, coronal or sagittal slice of a volume through a transfer function (image + depth)."};

SliceRenderer::SliceRenderer() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  for (Property* p :
       std::initializer_list<Property*>{&axis_, &slice_, &position_, &tf_, &interpolation_, &keepAspect_, &region_})
    addProperty(*p);
  for (Property* p : autoOpacity_.properties()) addProperty(*p);
  axis_.document(
      "The grid axis the slice is perpendicular to: axial is constant z (x right, y up), coronal constant y (x right, "
      "z up), sagittal constant x (y right, z up). The phantoms have y as the head axis, so their axial slice is the "
      "front view.");
  slice_.document(
      "The slice's index along the axis (clamped to the grid); -1 uses position instead, which keeps the same "
      "relative place for volumes of any size.");
  position_.document("Where the slice lies along its axis while slice is -1: 0 the first slice, 1 the last "
                     "(index floor(position * n)).",
                     "fraction of the extent (0..1)");
  tf_.document(
      "Maps the normalised value (the volume's data range to [0,1]) to colour and opacity: a pixel is the colour "
      "premultiplied by its alpha, and only pixels with alpha above 0 get the slice's depth.");
  interpolation_.document(
      "linear: each pixel mixes the four nearest voxels of the slice (smooth when enlarged); nearest: the nearest "
      "voxel's value (blocky, values exactly as stored).");
  keepAspect_.document(
      "On: the slice keeps its physical shape (the voxel spacing) and is centred with transparent margins; off: it is "
      "stretched to fill the image.");
  region_.document(
      "The part of the slice to show, as (u0, v0, u1, v1) in the slice's own axes (u to the right, v up; axial: x "
      "and y), enlarged to fit the image, e.g. the heart alone.",
      "fraction of the slice (0..1)");
}

void SliceRenderer::process(EvaluationContext&) {
  SliceSettings s = settings();
  s.transferFunction = autoOpacity_.apply(tf_.get(), in_.data());
  autoOpacity_.mark(tf_);
  s.linear = interpolation_.is("linear");
  Image image = renderSlice(*in_.data(), s, out_.requestedSize());
  if (autoOpacity_.isAuto() && autoOpacity_.hasRoi()) outlineRoi(image, *in_.data(), s);
  out_.setData(std::make_shared<const Image>(std::move(image)));
}

SliceSettings SliceRenderer::settings() const {
  SliceSettings s;
  s.axis = axis_.is("coronal") ? SliceSettings::Axis::Coronal
           : axis_.is("sagittal") ? SliceSettings::Axis::Sagittal
                                  : SliceSettings::Axis::Axial;
  s.slice = slice_.get();
  s.position = position_.get();
  s.keepAspect = keepAspect_.get();
  s.region = region_.get();
  return s;
}

void SliceRenderer::outlineRoi(Image& image, const Volume& volume, const SliceSettings& s) const {
  // The region of interest's rectangle in this slice's plane, one pixel
  // wide in the threshold mark's orange, so the picture says which voxels
  // chose the threshold.
  if (image.width() <= 0 || image.height() <= 0) return;
  const glm::vec3 lo = autoOpacity_.roiLow(), hi = autoOpacity_.roiHigh();
  const glm::ivec2 size(image.width(), image.height());
  const glm::vec2 p0 = pixelAt(volume, s, size, lo), p1 = pixelAt(volume, s, size, hi);
  const glm::ivec2 q0 = glm::clamp(glm::ivec2(glm::floor(glm::min(p0, p1))), glm::ivec2(0),
                                   glm::ivec2(image.width() - 1, image.height() - 1));
  const glm::ivec2 q1 = glm::clamp(glm::ivec2(glm::floor(glm::max(p0, p1))), glm::ivec2(0),
                                   glm::ivec2(image.width() - 1, image.height() - 1));
  const glm::vec4 orange(1.0f, 0.67f, 0.24f, 1.0f);
  for (int x = q0.x; x <= q1.x; ++x) image.color(x, q0.y) = image.color(x, q1.y) = orange;
  for (int y = q0.y; y <= q1.y; ++y) image.color(q0.x, y) = image.color(q1.x, y) = orange;
}

void SliceRenderer::handleEvent(Event& event) {
  // Ctrl + left drag draws the region of interest of the automatic
  // threshold: the rectangle from the press to the mouse, through the
  // whole volume across the slice.
  auto* mouse = dynamic_cast<MouseEvent*>(&event);
  const auto volume = in_.data();
  if (!mouse || !volume) return Processor::handleEvent(event);
  using A = MouseEvent::Action;
  const bool ctrl = (mouse->modifiers() & Control) != 0;
  if (mouse->action() == A::Press && mouse->button() == MouseButton::Left && ctrl) {
    drawingRoi_ = true;
    roiStart_ = mouse->position();
  }
  if (!drawingRoi_) return Processor::handleEvent(event);
  const SliceSettings s = settings();
  const glm::ivec2 view = glm::max(mouse->viewSize(), glm::ivec2(1));
  const glm::vec3 from = modelPointAt(*volume, s, view, roiStart_);
  const glm::vec3 to = modelPointAt(*volume, s, view, mouse->position());
  const int w = 3 - sliceUAxis(s.axis) - sliceVAxis(s.axis);
  glm::vec3 lo = glm::min(from, to), hi = glm::max(from, to);
  lo[w] = 0.0f;
  hi[w] = 1.0f;
  if (mouse->action() == A::Move || mouse->action() == A::Release) autoOpacity_.setRoi(lo, hi);
  if (mouse->action() == A::Release) drawingRoi_ = false;
  event.markHandled();
}

}  // namespace voxflow
