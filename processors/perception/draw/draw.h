#pragma once
// 2D drawing on a CPU Image: filled rectangles and anti-aliased lines, for
// overlays (legends, cross-hairs, labels). Text is in text.h.
//
// Conventions (the same for every function here and in text.h):
//  - Pixel (x, y) covers [x, x+1) x [y, y+1); (0,0) is the top-left corner,
//    so the centre of pixel (3, 5) is (3.5, 5.5).
//  - Colours are PREMULTIPLIED RGBA, like Image's colour: half-transparent
//    red is (0.5, 0, 0, 0.5). Drawing composes OVER what is there:
//      dst = c * coverage + dst * (1 - c.a * coverage)
//    with coverage in [0,1] (1 inside a rectangle; the anti-aliased
//    footprint of a line or a glyph).
//  - Drawing clips to the image and leaves the depth buffer unchanged
//    (overlays are 2D; a consumer that cares about depth sees the scene's).
//
// The functions live in voxflow::draw and are also declared in voxflow, so
// both `draw::fillRect(img, ...)` and `fillRect(img, ...)` work.
#include <glm/glm.hpp>

#include "voxflow/data/image.h"

namespace voxflow::draw {

// Fills the rectangle of `size` pixels whose top-left pixel is `topLeft`.
void fillRect(Image& image, glm::ivec2 topLeft, glm::ivec2 size, glm::vec4 premultipliedColor);

// An anti-aliased line of `thickness` pixels from `a` to `b` (pixel
// coordinates as above, so a horizontal line through the centres of row 5
// goes at y = 5.5), with butt ends. A line of thickness 1 along pixel
// centres covers exactly that row or column.
void drawLine(Image& image, glm::vec2 a, glm::vec2 b, glm::vec4 color, float thickness);

// Composes one colour over a pixel with the given coverage (clipped; does
// nothing outside the image). The primitive the others use.
void blendPixel(Image& image, int x, int y, glm::vec4 premultipliedColor, float coverage = 1.0f);

// Outline of a rectangle, `thickness` pixels inside its bounds.
void strokeRect(Image& image, glm::ivec2 topLeft, glm::ivec2 size, glm::vec4 premultipliedColor, int thickness = 1);

}  // namespace voxflow::draw

namespace voxflow {
using draw::blendPixel;
using draw::drawLine;
using draw::fillRect;
using draw::strokeRect;
}  // namespace voxflow
