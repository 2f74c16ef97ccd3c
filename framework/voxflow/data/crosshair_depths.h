#pragma once
// CrosshairDepths: what a DepthCrosshair found under its lines, for overlays
// that print it (DepthLegend). A data type of its own so that the legend
// reads the cross-hair's result instead of recomputing it: one mapping, one
// set of numbers, and the legend can never disagree with the colours.
// Its port kind is in voxflow/ports/crosshair_depths_port.h.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/properties/transfer_function.h"

namespace voxflow {

struct CrosshairBand {
  float nearest = 0.0f;    // normalised depth (Image convention)
  float farthest = 0.0f;
  float nearestMm = 0.0f;  // Image::worldDepth: distance from the eye
  float farthestMm = 0.0f;
  float tStart = 0.0f;     // gradient positions of nearest / farthest
  float tEnd = 0.0f;
  int pixels = 0;          // cross-hair pixels in this band
};

struct CrosshairDepths {
  glm::ivec2 imageSize{0};
  glm::vec2 position{0.5f};   // normalised cursor, (0,0) top-left
  glm::ivec2 cursorPixel{0};  // the pixel the lines cross at
  bool relative = true;       // relative mapping: colours hold for this cursor position only
  TransferFunction gradient;  // the colour ramp, t = 0 nearest
  glm::vec2 depthRangeMm{0.0f, 1.0f};
  int backgroundPixels = 0;   // cross-hair pixels with no hit (depth 1)
  // Distinct depths under both lines, nearest first (absolute mapping: the
  // same grouping, t = depth).
  std::vector<CrosshairBand> bands;
  // Along the horizontal line (the cursor's row), per column, and along the
  // vertical line (the cursor's column), per row: normalised depth
  // (1 = background) and its gradient position.
  std::vector<float> rowDepth;
  std::vector<float> rowT;
  std::vector<float> columnDepth;
  std::vector<float> columnT;
};

}  // namespace voxflow
