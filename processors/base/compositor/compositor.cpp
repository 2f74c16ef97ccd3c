#include "base/compositor/compositor.h"

#include <algorithm>

namespace voxflow {

using namespace image_rules;

Image compositeImages(const Image& a, const Image& b, CompositeMode mode, const CoverageRule& coverage) {
  const int w = std::max(a.width(), b.width()), h = std::max(a.height(), b.height());
  Image out(w, h);
  const glm::vec2 range = a.empty() ? b.depthRange() : b.empty() ? a.depthRange() : unionRange(a, b);
  out.setDepthRange(range);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Pixel pa = pixelAt(a, x, y), pb = pixelAt(b, x, y);
      const float da = remapDepth(a, pa.depth, range), db = remapDepth(b, pb.depth, range);
      glm::vec4& c = out.color(x, y);
      float& d = out.depth(x, y);
      switch (mode) {
        case CompositeMode::Blend:
          c = pa.color + pb.color * (1.0f - pa.color.a);
          d = std::min(da, db);
          break;
        case CompositeMode::Mask:
          if (coverage.covered(pa.color)) {
            c = pa.color;
            d = da;
          } else {
            c = pb.color;
            d = db;
          }
          break;
        case CompositeMode::DepthTest:
          if (da <= db) c = pa.color + pb.color * (1.0f - pa.color.a);
          else c = pb.color + pa.color * (1.0f - pb.color.a);
          d = std::min(da, db);
          break;
      }
    }
  return out;
}

const ProcessorInfo Compositor::processorInfo{
    "Compositor", "Compositor", "Image Operation",
    "Combines two images: a blended over b, b masked by a's background colour (b shows only where a is "
    "background), or a depth test."};

Compositor::Compositor() : Processor(processorInfo) {
  addPort(a_);
  addPort(b_);
  addPort(out_);
  addProperty(mode_);
  addProperty(coverage_);
  addProperty(background_);
  addProperty(tolerance_);
  mode_.document(
      "blend: a over b (premultiplied), the nearer depth; mask: a's covered pixels unchanged and b only where a "
      "shows the background (see coverage); depth_test: per pixel the nearer image over the farther (a wins ties).");
  coverage_.document(
      "What \"a shows the background\" means for mask: background_color: no component of a's pixel differs from "
      "background_color by more than tolerance; alpha: a's alpha is at most tolerance. Unused by blend and "
      "depth_test.");
  background_.document(
      "The colour of a's background for mask (straight RGBA, compared with a's premultiplied pixels); the default "
      "(0,0,0,0) is a renderer's transparent background.");
  tolerance_.document(
      "How far a pixel may lie from the background (its largest component difference, or its alpha in the alpha "
      "test) and still count as background for mask; raise it for noisy or anti-aliased edges.",
      "fraction of full intensity (0..1)");
}

void Compositor::process(EvaluationContext&) {
  CoverageRule rule;
  rule.test = coverage_.is("alpha") ? CoverageRule::Test::Alpha : CoverageRule::Test::BackgroundColor;
  rule.background = background_.get();
  rule.tolerance = tolerance_.get();
  const CompositeMode mode = mode_.is("mask")         ? CompositeMode::Mask
                             : mode_.is("depth_test") ? CompositeMode::DepthTest
                                                      : CompositeMode::Blend;
  out_.setData(std::make_shared<const Image>(compositeImages(*a_.data(), *b_.data(), mode, rule)));
}

}  // namespace voxflow
