#include "volume/slice_renderer/slice_renderer.h"

#include <algorithm>
#include <cmath>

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

Image renderSlice(const Volume& volume, const SliceSettings& s, glm::ivec2 size) {
  const Frame f = frameOf(s.axis);
  const glm::ivec3 dims = volume.dimensions();
  const int nu = dims[f.u], nv = dims[f.v];
  if (size.x <= 0 || size.y <= 0) size = {nu, nv};
  Image out(size.x, size.y);
  const float extentW = volume.worldExtent()[f.w];
  out.setDepthRange({0.0f, extentW > 0.0f ? extentW : 1.0f});
  const int k = sliceIndex(volume, s);
  const float depth = (k + 0.5f) / static_cast<float>(dims[f.w]);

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
  const glm::vec2 origin = (glm::vec2(size) - rect) * 0.5f;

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
}

void SliceRenderer::process(EvaluationContext&) {
  SliceSettings s;
  s.axis = axis_.is("coronal") ? SliceSettings::Axis::Coronal
           : axis_.is("sagittal") ? SliceSettings::Axis::Sagittal
                                  : SliceSettings::Axis::Axial;
  s.slice = slice_.get();
  s.position = position_.get();
  s.transferFunction = autoOpacity_.apply(tf_.get(), in_.data());
  s.linear = interpolation_.is("linear");
  s.keepAspect = keepAspect_.get();
  s.region = region_.get();
  out_.setData(std::make_shared<const Image>(renderSlice(*in_.data(), s, out_.requestedSize())));
}

}  // namespace voxflow
