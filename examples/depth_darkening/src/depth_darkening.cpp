#include "depth_darkening.h"

#include <algorithm>
#include <cmath>

namespace depth_darkening {

const voxflow::ProcessorInfo DepthDarkening::processorInfo{
    "DepthDarkening", "Depth Darkening", "Image Operation",
    "Unsharp masking of the depth buffer (Luft et al. 2006): darkens what lies behind its surroundings."};

std::vector<float> depthDifference(const voxflow::Image& image, float sigma) {
  const int w = image.width(), h = image.height();
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0f * sigma)));
  std::vector<float> kernel(2 * radius + 1);
  float sum = 0.0f;
  for (int i = -radius; i <= radius; ++i) sum += kernel[i + radius] = std::exp(-0.5f * i * i / (sigma * sigma));
  for (auto& k : kernel) k /= sum;
  std::vector<float> row(static_cast<std::size_t>(w) * h), blurred(row.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float acc = 0.0f;
      for (int i = -radius; i <= radius; ++i) acc += kernel[i + radius] * image.depth(std::clamp(x + i, 0, w - 1), y);
      row[static_cast<std::size_t>(y) * w + x] = acc;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float acc = 0.0f;
      for (int i = -radius; i <= radius; ++i)
        acc += kernel[i + radius] * row[static_cast<std::size_t>(std::clamp(y + i, 0, h - 1)) * w + x];
      blurred[static_cast<std::size_t>(y) * w + x] = acc - image.depth(x, y);
    }
  return blurred;
}

DepthDarkening::DepthDarkening() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(sigma_);
  addProperty(strength_);
  addProperty(halo_);
}

void DepthDarkening::process(voxflow::EvaluationContext&) {
  auto out = std::make_shared<voxflow::Image>(*in_.data());
  const std::vector<float> dd = depthDifference(*out, sigma_.get());
  const float strength = strength_.get();
  const bool halo = halo_.get();
  for (int y = 0; y < out->height(); ++y)
    for (int x = 0; x < out->width(); ++x) {
      const float darkening = std::clamp(strength * std::max(-dd[static_cast<std::size_t>(y) * out->width() + x], 0.0f),
                                         0.0f, 1.0f);
      glm::vec4& c = out->color(x, y);
      if (out->depth(x, y) < 1.0f) {
        c = glm::vec4(glm::vec3(c) * (1.0f - darkening), c.a);
      } else if (halo) {
        // Black at opacity `darkening` under what is there (premultiplied "over").
        c = c + glm::vec4(0.0f, 0.0f, 0.0f, darkening) * (1.0f - c.a);
      }
    }
  out_.setData(std::move(out));
}

}  // namespace depth_darkening
