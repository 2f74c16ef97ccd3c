#include "perception/edge_detect/edge_detect.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "voxflow/image/image_rules.h"

namespace voxflow {

namespace {

float channelValue(const Image& img, int x, int y, EdgeSettings::Channel ch) {
  x = std::clamp(x, 0, img.width() - 1);
  y = std::clamp(y, 0, img.height() - 1);
  switch (ch) {
    case EdgeSettings::Channel::Luminance: return image_rules::brightness(img.color(x, y));
    case EdgeSettings::Channel::Alpha: return img.color(x, y).a;
    // Nearness, so the gradient points to the nearer side like it points to
    // the brighter side of a colour edge.
    case EdgeSettings::Channel::Depth: return 1.0f - img.depth(x, y);
  }
  return 0.0f;
}

// Smoothing weights across the derivative direction, and the normaliser
// that makes a unit step read 0.5.
struct Kernel3 {
  float side, centre, norm;
};
Kernel3 kernelOf(EdgeSettings::Kernel k) {
  switch (k) {
    case EdgeSettings::Kernel::Sobel: return {1.0f, 2.0f, 8.0f};
    case EdgeSettings::Kernel::Scharr: return {3.0f, 10.0f, 32.0f};
    case EdgeSettings::Kernel::Prewitt: return {1.0f, 1.0f, 6.0f};
  }
  return {1.0f, 2.0f, 8.0f};
}

// Separable Gaussian of standard deviation `sigma` pixels, clamped border.
void gaussianBlur(std::vector<float>& c, int w, int h, float sigma) {
  const int r = std::max(1, static_cast<int>(std::ceil(3.0f * sigma)));
  std::vector<float> k(static_cast<std::size_t>(2 * r + 1));
  float sum = 0.0f;
  for (int i = -r; i <= r; ++i) sum += k[i + r] = std::exp(-0.5f * i * i / (sigma * sigma));
  for (float& x : k) x /= sum;
  std::vector<float> t(c.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float a = 0.0f;
      for (int i = -r; i <= r; ++i) a += k[i + r] * c[static_cast<std::size_t>(y) * w + std::clamp(x + i, 0, w - 1)];
      t[static_cast<std::size_t>(y) * w + x] = a;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float a = 0.0f;
      for (int i = -r; i <= r; ++i) a += k[i + r] * t[static_cast<std::size_t>(std::clamp(y + i, 0, h - 1)) * w + x];
      c[static_cast<std::size_t>(y) * w + x] = a;
    }
}

// Keeps the edge pixels whose 8-connected fragment has at least `minLength` pixels.
std::vector<glm::ivec2> dropShortFragments(const std::vector<glm::ivec2>& edges, int w, int h, int minLength) {
  std::vector<int> label(static_cast<std::size_t>(w) * h, -1);  // -1 none, -2 unvisited edge, >= 0 fragment
  for (const auto& e : edges) label[static_cast<std::size_t>(e.y) * w + e.x] = -2;
  std::vector<int> sizes;
  std::vector<glm::ivec2> stack;
  for (const auto& e : edges) {
    if (label[static_cast<std::size_t>(e.y) * w + e.x] != -2) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    stack.push_back(e);
    label[static_cast<std::size_t>(e.y) * w + e.x] = id;
    while (!stack.empty()) {
      const glm::ivec2 p = stack.back();
      stack.pop_back();
      ++sizes[id];
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
          const int x = p.x + i, y = p.y + j;
          if (x < 0 || y < 0 || x >= w || y >= h) continue;
          int& l = label[static_cast<std::size_t>(y) * w + x];
          if (l != -2) continue;
          l = id;
          stack.push_back({x, y});
        }
    }
  }
  std::vector<glm::ivec2> kept;
  for (const auto& e : edges)
    if (sizes[label[static_cast<std::size_t>(e.y) * w + e.x]] >= minLength) kept.push_back(e);
  return kept;
}

struct Gradients {
  std::vector<float> gx, gy, mag;
};

Gradients gradients(const Image& img, const EdgeSettings& s) {
  const int w = img.width(), h = img.height();
  Gradients g;
  g.gx.assign(static_cast<std::size_t>(w) * h, 0.0f);
  g.gy = g.gx;
  g.mag = g.gx;
  if (w == 0 || h == 0) return g;
  // The channel once (pre-filtered when asked), then with a one-pixel
  // clamped border.
  std::vector<float> c(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) c[static_cast<std::size_t>(y) * w + x] = channelValue(img, x, y, s.channel);
  if (s.smoothing > 0.0f) gaussianBlur(c, w, h, s.smoothing);
  const int pw = w + 2;
  std::vector<float> v(static_cast<std::size_t>(pw) * (h + 2));
  for (int y = -1; y <= h; ++y)
    for (int x = -1; x <= w; ++x)
      v[static_cast<std::size_t>(y + 1) * pw + (x + 1)] =
          c[static_cast<std::size_t>(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)];
  auto at = [&](int x, int y) { return v[static_cast<std::size_t>(y + 1) * pw + (x + 1)]; };
  const Kernel3 k = kernelOf(s.kernel);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float gx = (k.side * (at(x + 1, y - 1) - at(x - 1, y - 1)) + k.centre * (at(x + 1, y) - at(x - 1, y)) +
                        k.side * (at(x + 1, y + 1) - at(x - 1, y + 1))) / k.norm;
      const float gy = (k.side * (at(x - 1, y + 1) - at(x - 1, y - 1)) + k.centre * (at(x, y + 1) - at(x, y - 1)) +
                        k.side * (at(x + 1, y + 1) - at(x + 1, y - 1))) / k.norm;
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      g.gx[i] = gx;
      g.gy[i] = gy;
      g.mag[i] = std::sqrt(gx * gx + gy * gy);
    }
  return g;
}

}  // namespace

glm::ivec4 regionPixels(glm::vec4 r, int w, int h) {
  if (!(r.x < r.z) || !(r.y < r.w))
    throw std::runtime_error("the edge region (" + std::to_string(r.x) + ", " + std::to_string(r.y) + ", " +
                             std::to_string(r.z) + ", " + std::to_string(r.w) +
                             ") is empty: x0 must be less than x1 and y0 less than y1 (the whole image is 0, 0, 1, 1)");
  // Pixel x is inside when its centre (x + 0.5) / w lies in [x0, x1].
  auto first = [](float f, int n) { return std::clamp(static_cast<int>(std::ceil(f * n - 0.5f)), 0, n); };
  auto end = [](float f, int n) { return std::clamp(static_cast<int>(std::floor(f * n - 0.5f)) + 1, 0, n); };
  return {first(r.x, w), first(r.y, h), end(r.z, w), end(r.w, h)};
}

std::vector<float> gradientMagnitude(const Image& image, const EdgeSettings& settings) {
  return gradients(image, settings).mag;
}

Image detectEdges(const Image& img, const EdgeSettings& s) {
  const int w = img.width(), h = img.height();
  Image out(w, h);
  out.setDepthRange(img.depthRange());
  if (w == 0 || h == 0) return out;
  const Gradients g = gradients(img, s);
  auto mag = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= w || y >= h) return 0.0f;
    return g.mag[static_cast<std::size_t>(y) * w + x];
  };
  // Edge pixels: above the threshold, and (thin) a maximum along the
  // gradient. The gradient points to larger values, so a step keeps the
  // pixel on its brighter (alpha: inside; depth: nearer) side.
  std::vector<glm::ivec2> edges;
  const float threshold = std::max(s.threshold, 1e-6f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const float m = g.mag[i];
      if (m < threshold) continue;
      if (s.thin) {
        // The gradient direction rounded to one of the 8 neighbours.
        const float angle = std::atan2(g.gy[i], g.gx[i]);
        const int octant = static_cast<int>(std::lround(angle / (3.14159265f / 4.0f)));
        static const int dx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
        static const int dy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
        const int o = ((octant % 8) + 8) % 8;
        const float ahead = mag(x + dx[o], y + dy[o]);
        const float behind = mag(x - dx[o], y - dy[o]);
        // A maximum along the gradient; on a plateau (a symmetric step
        // reads equal on both of its pixels) the last pixel before it falls.
        if (!(m >= behind && m > ahead)) continue;
      }
      edges.push_back({x, y});
    }
  if (s.minLength > 1) edges = dropShortFragments(edges, w, h, s.minLength);
  const glm::ivec4 keep = regionPixels(s.region, w, h);
  auto inRegion = [&](int x, int y) { return x >= keep.x && y >= keep.y && x < keep.z && y < keep.w; };
  if (!isWholeImage(s.region))
    edges.erase(std::remove_if(edges.begin(), edges.end(), [&](glm::ivec2 e) { return !inRegion(e.x, e.y); }),
                edges.end());
  // The depth an edge carries: the nearest around it.
  auto nearDepth = [&](int x, int y) {
    float d = 1.0f;
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i) {
        const int xx = std::clamp(x + i, 0, w - 1), yy = std::clamp(y + j, 0, h - 1);
        d = std::min(d, img.depth(xx, yy));
      }
    return d;
  };
  // Dilate: coverage by distance to the nearest edge pixel.
  const float half = 0.5f * std::max(s.thickness, 1.0f);
  const int reach = static_cast<int>(std::ceil(half + 0.5f));
  std::vector<float> coverage(static_cast<std::size_t>(w) * h, 0.0f);
  for (const auto& e : edges) {
    const float d0 = nearDepth(e.x, e.y);
    for (int j = -reach; j <= reach; ++j)
      for (int i = -reach; i <= reach; ++i) {
        const int x = e.x + i, y = e.y + j;
        if (!inRegion(x, y)) continue;
        const float c = std::clamp(half + 0.5f - std::sqrt(float(i * i + j * j)), 0.0f, 1.0f);
        if (c <= 0.0f) continue;
        const std::size_t k = static_cast<std::size_t>(y) * w + x;
        coverage[k] = std::max(coverage[k], c);
        out.depths()[k] = std::min(out.depths()[k], d0);
      }
  }
  const glm::vec4 color = premultiply(s.color);
  for (std::size_t k = 0; k < coverage.size(); ++k) out.colors()[k] = color * coverage[k];
  return out;
}

const ProcessorInfo EdgeDetect::processorInfo{
    "EdgeDetect", "Edge Detect", "Image Operation",
    "Finds the edges of a rendered image (Sobel, Scharr or Prewitt on luminance, alpha or depth) above a gradient "
    "threshold and draws them in a colour and thickness over a transparent background."};

EdgeDetect::EdgeDetect() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  for (Property* p : std::initializer_list<Property*>{&kernel_, &channel_, &threshold_, &color_, &thickness_, &thin_,
                                                      &smoothing_, &minLength_, &region_})
    addProperty(*p);
  kernel_.document(
      "The derivative filter: sobel (the usual), scharr (closer to the same response in every direction) or prewitt "
      "(unweighted); each is scaled so that a unit step reads 0.5, so a threshold means the same with any of them.");
  channel_.document(
      "What the edges are found in: luminance (the colour as seen over black), alpha (the silhouette of what was "
      "rendered) or depth (jumps in distance, also inside a silhouette).");
  threshold_.document(
      "Only edges whose normalised gradient length is at least this show (a unit step reads 0.5); higher keeps only "
      "strong edges.",
      "gradient length (unit step = 0.5)");
  color_.document("The colour of the drawn edges (straight RGBA; its alpha is their opacity), over transparent.");
  thickness_.document("Width of the drawn edge (a dilation of the detected edge, anti-aliased at its rim).", "px");
  thin_.document(
      "On: keeps one pixel across each edge (the object's own outermost pixel) before the thickness is applied, so "
      "the width is exactly thickness; off: every pixel above the threshold is edge (soft edges give wide bands).");
  smoothing_.document(
      "Blur the channel by a Gaussian of this standard deviation before finding edges: noise of a real scan stops "
      "making edges (a blurred step reads less, so lower the threshold); 0 is off.",
      "px");
  minLength_.document(
      "Drop edge fragments (8-connected edge pixels) with fewer pixels than this: what noise leaves is short, a real "
      "boundary long; 0 keeps all.",
      "px");
  region_.document(
      "Edges are kept only inside this rectangle (a region of interest, e.g. around the heart, so the chest wall's "
      "edges stay off the picture); (0, 0, 1, 1) is the whole image.",
      "fraction of the image, from its top-left corner");
}

void EdgeDetect::process(EvaluationContext&) {
  EdgeSettings s;
  s.kernel = kernel_.is("scharr") ? EdgeSettings::Kernel::Scharr
             : kernel_.is("prewitt") ? EdgeSettings::Kernel::Prewitt
                                     : EdgeSettings::Kernel::Sobel;
  s.channel = channel_.is("luminance") ? EdgeSettings::Channel::Luminance
              : channel_.is("depth")   ? EdgeSettings::Channel::Depth
                                       : EdgeSettings::Channel::Alpha;
  s.threshold = threshold_.get();
  s.color = color_.get();
  s.thickness = thickness_.get();
  s.thin = thin_.get();
  s.smoothing = smoothing_.get();
  s.minLength = minLength_.get();
  s.region = region_.get();
  out_.setData(std::make_shared<const Image>(detectEdges(*in_.data(), s)));
}

}  // namespace voxflow
