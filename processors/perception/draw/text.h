#pragma once
// Text on a CPU Image, rendered with a real font: DejaVu Sans (Debian
// fonts-dejavu-core) through stb_truetype, anti-aliased, with kerning. UTF-8;
// every glyph of the font works, "−" (U+2212) and "…" (U+2026) included.
//
// The font file is looked up once: $VOXFLOW_FONT, then DejaVuSans.ttf in the
// usual Debian/Fedora/Arch folders. Without one, text falls back to a small
// built-in ASCII bitmap font (stb_easy_font; "−" is drawn as "-" and "…" as
// "...") so that rendering never fails for want of a font; fontName() says
// which is in use.
//
// Conventions as in draw.h: premultiplied colour composed over the image,
// clipped, depth unchanged.
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "voxflow/data/image.h"

namespace voxflow::draw {

// Line height in pixels at `scale` 1 (the font's ascent + descent). A scale
// of 2 renders the font at twice the pixel height (rasterised at that size,
// not enlarged).
inline constexpr int kTextPixelHeight = 13;

// The width and height in pixels that drawText covers for `text` ('\n'
// starts a new line). Height is lines * line height; the empty string is
// (0, line height).
glm::ivec2 textSize(std::string_view text, int scale = 1);

// Draws `text` with the top-left of its first line's box at `topLeft`.
void drawText(Image& image, glm::ivec2 topLeft, std::string_view text, glm::vec4 color, int scale = 1);

// "DejaVu Sans (/usr/share/fonts/...)" or "built-in bitmap font".
std::string fontName();
bool hasTrueTypeFont();

}  // namespace voxflow::draw

namespace voxflow {
using draw::drawText;
using draw::textSize;
}  // namespace voxflow
