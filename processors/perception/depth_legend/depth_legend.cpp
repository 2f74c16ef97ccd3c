#include "perception/depth_legend/depth_legend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "perception/depth_mapping.h"
#include "perception/draw/draw.h"
#include "perception/draw/text.h"
#include "voxflow/image/premultiply.h"

namespace voxflow {
namespace {

constexpr const char* kTitle = "Depth under the cross-hair";
constexpr const char* kRelative1 = "Relative colours: valid for this";
constexpr const char* kRelative2 = "cursor position only";

std::string mm(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

std::string formatDepthRange(float nearestMm, float farthestMm) {
  if (std::fabs(farthestMm - nearestMm) < 0.05f) return mm(nearestMm) + " mm";
  return mm(nearestMm) + " - " + mm(farthestMm) + " mm";
}

const ProcessorInfo DepthLegend::processorInfo{
    "DepthLegend", "Depth Legend", "Image Operation",
    "The colour key of a DepthCrosshair: the distinct depths under the cursor in mm with their colours, "
    "a note that relative colours hold for this cursor position only, and a depth profile."};

DepthLegend::DepthLegend() : Processor(processorInfo) {
  addPort(imageIn_);
  addPort(depthsIn_);
  addPort(imageOut_);
  addProperty(enabled_);
  addProperty(corner_);
  addProperty(textScale_);
  addProperty(profile_);
  addProperty(maxBands_);
  addProperty(panelOpacity_);
  enabled_.document("Off passes the image on as it is.");
  corner_.document("The image corner the legend panel is drawn in.");
  textScale_.document("Size of the legend: text 13 px high at 1, twice that at 2, and the panel with it.");
  profile_.document(
      "Plots the depth along the cross-hair's horizontal line (row: x is the image column, down is farther, points "
      "in the cross-hair's colours) or its vertical line (column); off: no plot.");
  maxBands_.document("At most this many distinct depths are listed, nearest first; the rest are counted "
                     "(\"+ 3 more\").");
  panelOpacity_.document("Opacity of the dark panel behind the legend; 0 draws the text straight on the image.",
                         "opacity (0..1)");
}

std::vector<std::string> DepthLegend::textLines(const CrosshairDepths& d, int maxBands) {
  std::vector<std::string> lines{kTitle};
  const int n = static_cast<int>(d.bands.size());
  for (int i = 0; i < std::min(n, maxBands); ++i)
    lines.push_back(formatDepthRange(d.bands[i].nearestMm, d.bands[i].farthestMm));
  if (n > maxBands) lines.push_back("+ " + std::to_string(n - maxBands) + " more");
  if (n == 0) lines.push_back("(nothing hit)");
  if (d.relative) {
    lines.push_back(kRelative1);
    lines.push_back(kRelative2);
  } else {
    lines.push_back("Absolute: " + mm(d.depthRangeMm.x) + " mm (near) to " + mm(d.depthRangeMm.y) + " mm");
  }
  return lines;
}

void DepthLegend::process(EvaluationContext&) {
  const auto in = imageIn_.data();
  const auto depths = depthsIn_.data();
  if (!enabled_.get() || in->empty()) {
    imageOut_.setData(in);
    return;
  }
  auto out = std::make_shared<Image>(*in);
  const int s = textScale_.get();
  const int pad = 6 * s;
  const int lh = draw::textSize("Ag", s).y + 2 * s;
  const int swatchW = 28 * s;
  const glm::vec4 white(0.95f, 0.95f, 0.95f, 1.0f);
  const glm::vec4 grey(0.7f, 0.7f, 0.7f, 1.0f);

  const auto lines = textLines(*depths, maxBands_.get());
  const int nBands = std::min(static_cast<int>(depths->bands.size()), maxBands_.get());
  // Width: the widest line, band lines indented by the swatch.
  int width = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const bool band = i >= 1 && static_cast<int>(i) <= nBands;
    width = std::max(width, draw::textSize(lines[i], s).x + (band ? swatchW + pad : 0));
  }
  const bool absolute = !depths->relative;
  const int rampH = absolute ? lh : 0;
  const bool alongColumn = profile_.is("column");
  const auto& rd = alongColumn ? depths->columnDepth : depths->rowDepth;
  const auto& rt = alongColumn ? depths->columnT : depths->rowT;
  const bool profile = !profile_.is("off") && !rd.empty();
  const int profileH = profile ? 56 * s : 0;
  // The profile: depth along the line over the range hit there.
  float lo = 1.0f, hi = 0.0f;
  for (float d : rd)
    if (d < 1.0f) lo = std::min(lo, d), hi = std::max(hi, d);
  const auto worldMm = [&](float d) {
    return depths->depthRangeMm.x + d * (depths->depthRangeMm.y - depths->depthRangeMm.x);
  };
  const std::string along = alongColumn ? "Along the column: " : "Along the row: ";
  const std::string profileTitle =
      hi >= lo ? along + mm(worldMm(lo)) + " - " + mm(worldMm(hi)) + " mm" : along + "nothing hit";
  if (profile) width = std::max({width, 160 * s, draw::textSize(profileTitle, s).x});
  const int height = pad + static_cast<int>(lines.size()) * lh + (absolute ? rampH + pad / 2 : 0) +
                     (profile ? profileH + pad : 0) + pad;
  const int panelW = width + 2 * pad;

  glm::ivec2 origin(8 * s, 8 * s);
  const std::string& corner = corner_.get();
  if (corner == "top-right" || corner == "bottom-right") origin.x = out->width() - panelW - 8 * s;
  if (corner == "bottom-left" || corner == "bottom-right") origin.y = out->height() - height - 8 * s;
  draw::fillRect(*out, origin, {panelW, height}, premultiply(glm::vec3(0.05f, 0.05f, 0.08f), panelOpacity_.get()));
  draw::strokeRect(*out, origin, {panelW, height}, premultiply(glm::vec3(grey), 0.8f), 1);

  const auto& gradient = depths->gradient;
  auto ramp = [&](glm::ivec2 at, glm::ivec2 size, float t0, float t1) {
    for (int x = 0; x < size.x; ++x) {
      const float f = size.x > 1 ? static_cast<float>(x) / static_cast<float>(size.x - 1) : 0.0f;
      draw::fillRect(*out, {at.x + x, at.y}, {1, size.y}, depth::gradientColor(gradient, t0 + f * (t1 - t0)));
    }
    draw::strokeRect(*out, at - glm::ivec2(1), size + glm::ivec2(2), premultiply(glm::vec3(grey), 0.9f), 1);
  };

  int y = origin.y + pad;
  const int x0 = origin.x + pad;
  for (std::size_t i = 0; i < lines.size(); ++i, y += lh) {
    const bool band = i >= 1 && static_cast<int>(i) <= nBands;
    if (band) {
      const auto& b = depths->bands[i - 1];
      ramp({x0 + 1, y + 2 * s}, {swatchW - 2, lh - 5 * s}, b.tStart, b.tEnd);
      draw::drawText(*out, {x0 + swatchW + pad, y}, lines[i], white, s);
    } else {
      draw::drawText(*out, {x0, y}, lines[i], i == 0 ? white : grey, s);
    }
  }
  if (absolute) {
    ramp({x0 + 1, y + 2 * s}, {width - 2, rampH - 4 * s}, 0.0f, 1.0f);
    // Where the bands sit on the absolute ramp.
    for (int i = 0; i < nBands; ++i) {
      const auto& b = depths->bands[i];
      const int bx = x0 + 1 + static_cast<int>(std::lround(b.tStart * static_cast<float>(width - 3)));
      draw::fillRect(*out, {bx, y}, {std::max(1, s), rampH}, white);
    }
    y += rampH + pad / 2;
  }
  if (profile) {
    // x = image column (row), down = farther.
    const glm::ivec2 at(x0, y + lh);
    const glm::ivec2 size(width, profileH - lh);
    draw::drawText(*out, {x0, y}, profileTitle, grey, s);
    // Mid grey, so that both ends of any gradient (black, too) show.
    draw::fillRect(*out, at, size, {0.45f, 0.45f, 0.45f, 1.0f});
    draw::strokeRect(*out, at - glm::ivec2(1), size + glm::ivec2(2), premultiply(glm::vec3(grey), 0.6f), 1);
    const float span = std::max(hi - lo, 1e-6f);
    const int n = static_cast<int>(rd.size());
    for (int c = 0; c < n; ++c) {
      if (!(rd[c] < 1.0f)) continue;
      const int px = at.x + static_cast<int>(static_cast<float>(c) * static_cast<float>(size.x - 1) /
                                             static_cast<float>(std::max(n - 1, 1)));
      const float f = hi > lo ? (rd[c] - lo) / span : 0.5f;
      const int py = at.y + static_cast<int>(std::lround(f * static_cast<float>(size.y - 1)));
      draw::fillRect(*out, {px - s / 2, py - s}, {std::max(2, 2 * s), std::max(2, 2 * s)},
                     depth::gradientColor(gradient, rt[c]));
    }
    // Where the other line crosses.
    const int cursor = alongColumn ? depths->cursorPixel.y : depths->cursorPixel.x;
    const int cx = at.x + static_cast<int>(static_cast<float>(cursor) * static_cast<float>(size.x - 1) /
                                           static_cast<float>(std::max(n - 1, 1)));
    draw::fillRect(*out, {cx, at.y}, {1, size.y}, premultiply(glm::vec3(white), 0.5f));
  }
  imageOut_.setData(out);
}

}  // namespace voxflow
