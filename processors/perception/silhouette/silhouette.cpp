#include "perception/silhouette/silhouette.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "voxflow/image/premultiply.h"

namespace voxflow {

const ProcessorInfo Silhouette::processorInfo{
    "Silhouette", "Silhouette", "Image Operation",
    "Draws the outline of rendered geometry (coverage, depth jumps and, optionally, creases found from the depth) "
    "as an overlay with a colour and thickness."};

Image silhouette(const Image& in, const SilhouetteRule& rule) {
  const int w = in.width(), h = in.height();
  Image out(w, h);
  out.setDepthRange(in.depthRange());
  if (in.empty()) return out;
  auto covered = [&](int x, int y) { return in.color(x, y).a > 0.5f; };
  auto world = [&](int x, int y) { return in.worldDepth(in.depth(x, y)); };
  std::vector<char> edge(static_cast<std::size_t>(w) * h, 0);
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!covered(x, y)) continue;
      bool isEdge = false;
      const float d = world(x, y);
      for (int k = 0; k < 4 && !isEdge; ++k) {
        const int nx = x + dx[k], ny = y + dy[k];
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;  // the image border is no outline
        if (!covered(nx, ny)) isEdge = true;
        else if (world(nx, ny) - d > rule.depthThreshold) isEdge = true;
      }
      if (!isEdge && rule.creaseThreshold > 0.0f) {
        if (x > 0 && x + 1 < w && covered(x - 1, y) && covered(x + 1, y) &&
            std::abs(world(x - 1, y) - 2.0f * d + world(x + 1, y)) > rule.creaseThreshold)
          isEdge = true;
        if (y > 0 && y + 1 < h && covered(x, y - 1) && covered(x, y + 1) &&
            std::abs(world(x, y - 1) - 2.0f * d + world(x, y + 1)) > rule.creaseThreshold)
          isEdge = true;
      }
      edge[static_cast<std::size_t>(y) * w + x] = isEdge ? 1 : 0;
    }
  // Dilation to the thickness: coverage from the distance to the nearest edge pixel.
  const float half = 0.5f * rule.thickness;
  const int reach = static_cast<int>(std::ceil(half + 0.5f));
  const glm::vec4 premultiplied(glm::vec3(rule.color) * rule.color.a, rule.color.a);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float nearest = 1e30f, depth = 1.0f;
      for (int oy = -reach; oy <= reach; ++oy)
        for (int ox = -reach; ox <= reach; ++ox) {
          const int sx = x + ox, sy = y + oy;
          if (sx < 0 || sy < 0 || sx >= w || sy >= h || !edge[static_cast<std::size_t>(sy) * w + sx]) continue;
          nearest = std::min(nearest, std::sqrt(float(ox * ox + oy * oy)));
          depth = std::min(depth, in.depth(sx, sy));
        }
      const float coverage = std::clamp(half + 0.5f - nearest, 0.0f, 1.0f);
      if (coverage <= 0.0f) continue;
      out.color(x, y) = premultiplied * coverage;
      out.depth(x, y) = depth;
    }
  return out;
}

Silhouette::Silhouette() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  for (Property* p : std::initializer_list<Property*>{&color_, &thickness_, &depthThreshold_, &creaseThreshold_})
    addProperty(*p);
  color_.document("The outline's colour (straight RGBA; its alpha is the outline's opacity), over transparent.");
  thickness_.document("Width of the outline (a dilation of the edge pixels, anti-aliased at its rim).", "px");
  depthThreshold_.document(
      "A covered pixel next to one farther away than this (world depth) is outline too: occluding contours inside "
      "the picture; lower finds smaller steps in depth.",
      "mm");
  creaseThreshold_.document(
      "Also outline where the surface kinks: the second difference of the world depth across a pixel exceeds this; "
      "0 is off.",
      "mm");
}

void Silhouette::process(EvaluationContext&) {
  SilhouetteRule rule;
  rule.color = color_.get();
  rule.thickness = thickness_.get();
  rule.depthThreshold = depthThreshold_.get();
  rule.creaseThreshold = creaseThreshold_.get();
  out_.setData(std::make_shared<const Image>(silhouette(*in_.data(), rule)));
}

}  // namespace voxflow
