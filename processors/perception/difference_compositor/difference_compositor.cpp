#include "perception/difference_compositor/difference_compositor.h"

#include <algorithm>

namespace voxflow {

using namespace image_rules;

DifferenceSet classifyDifference(const glm::vec4& current, const glm::vec4& succeeding, const CoverageRule& coverage) {
  const bool c = coverage.covered(current), s = coverage.covered(succeeding);
  return c && s ? DifferenceSet::Both : c ? DifferenceSet::CurrentOnly : s ? DifferenceSet::SucceedingOnly
                                                                            : DifferenceSet::Neither;
}

glm::vec4 tintByBrightness(const glm::vec4& source, const glm::vec4& color) {
  // brightness(premultiplied) = luminance(straight) * alpha, so this is the
  // straight colour color.rgb * luminance(straight) at alpha source.a * color.a.
  const glm::vec4 tint = premultiply(color);
  return {glm::vec3(tint) * brightness(source), source.a * tint.a};
}

Image differenceImage(const Image& current, const Image& succeeding, const DifferenceSettings& s) {
  const int w = std::max(current.width(), succeeding.width()), h = std::max(current.height(), succeeding.height());
  Image out(w, h);
  const glm::vec2 range = unionRange(current, succeeding);
  out.setDepthRange(range);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Pixel c = pixelAt(current, x, y), n = pixelAt(succeeding, x, y);
      glm::vec4& color = out.color(x, y);
      float& depth = out.depth(x, y);
      switch (classifyDifference(c.color, n.color, s.coverage)) {
        case DifferenceSet::Neither:
          color = c.color;
          depth = remapDepth(current, c.depth, range);
          break;
        case DifferenceSet::CurrentOnly:
          color = tintByBrightness(c.color, s.currentColor);
          depth = remapDepth(current, c.depth, range);
          break;
        case DifferenceSet::SucceedingOnly:
          color = tintByBrightness(n.color, s.succeedingColor);
          depth = remapDepth(succeeding, n.depth, range);
          break;
        case DifferenceSet::Both:
          if (s.intersectionShowsCurrent) {
            color = c.color;
            depth = remapDepth(current, c.depth, range);
          } else {
            color = n.color;
            depth = remapDepth(succeeding, n.depth, range);
          }
          break;
      }
    }
  return out;
}

const ProcessorInfo DifferenceCompositor::processorInfo{
    "DifferenceCompositor", "Difference Compositor", "Image Operation",
    "Colour codes the difference of two time steps: current-only pixels by brightness times one colour (red), "
    "succeeding-only by another (green), the intersection as the chosen step's image (paper Fig. 1 right)."};

DifferenceCompositor::DifferenceCompositor() : Processor(processorInfo) {
  addPort(current_);
  addPort(succeeding_);
  addPort(out_);
  for (Property* p : std::initializer_list<Property*>{&currentColor_, &succeedingColor_, &intersection_, &coverage_,
                                                      &background_, &tolerance_})
    addProperty(*p);
  currentColor_.document(
      "Pixels covered in current only (what is there at t and gone at t+1) show their brightness times this colour "
      "(straight RGBA; its alpha multiplies theirs).");
  succeedingColor_.document(
      "Pixels covered in succeeding only (what arrives at t+1) show their brightness times this colour (straight "
      "RGBA; its alpha multiplies theirs).");
  intersection_.document("Pixels covered in both images show the current or the succeeding image's pixel as it is.");
  coverage_.document(
      "What \"covered\" means: background_color: some component differs from background_color by more than "
      "tolerance; alpha: alpha above tolerance (renderings over transparent).");
  background_.document(
      "The images' background (straight RGBA, compared with their premultiplied pixels); the default (0,0,0,0) is a "
      "renderer's transparent background.");
  tolerance_.document(
      "How far a pixel may lie from the background (its largest component difference, or its alpha in the alpha "
      "test) and still count as not covered.",
      "fraction of full intensity (0..1)");
}

void DifferenceCompositor::process(EvaluationContext&) {
  DifferenceSettings s;
  s.currentColor = currentColor_.get();
  s.succeedingColor = succeedingColor_.get();
  s.intersectionShowsCurrent = intersection_.is("current");
  s.coverage.test = coverage_.is("alpha") ? CoverageRule::Test::Alpha : CoverageRule::Test::BackgroundColor;
  s.coverage.background = background_.get();
  s.coverage.tolerance = tolerance_.get();
  out_.setData(std::make_shared<const Image>(differenceImage(*current_.data(), *succeeding_.data(), s)));
}

}  // namespace voxflow
