#include "perception/draw/text.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <vector>

#include "perception/draw/draw.h"

// stb_truetype compiled here, its symbols private to this file (static), so
// nothing clashes with another copy (Debian's libstb, Dear ImGui's).
#define STBTT_STATIC
#define STB_TRUETYPE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#include <stb/stb_truetype.h>
#include <stb/stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace voxflow::draw {
namespace {

// UTF-8 to code points; a malformed byte becomes U+FFFD.
std::vector<char32_t> decodeUtf8(std::string_view s) {
  std::vector<char32_t> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int extra = b < 0x80 ? 0 : (b >> 5) == 0x6 ? 1 : (b >> 4) == 0xE ? 2 : (b >> 3) == 0x1E ? 3 : -1;
    char32_t cp = extra <= 0 ? b : extra == 1 ? (b & 0x1F) : extra == 2 ? (b & 0x0F) : (b & 0x07);
    bool ok = extra >= 0 && i + extra < s.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if ((c >> 6) != 0x2) ok = false;
      else cp = (cp << 6) | (c & 0x3F);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += 1 + extra;
  }
  return out;
}

struct Font {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};
  bool ok = false;
  std::string path;
  int ascent = 0, descent = 0, lineGap = 0;
};

const Font& font() {
  static Font f;
  static std::once_flag once;
  std::call_once(once, [] {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("VOXFLOW_FONT"); env && *env) candidates.emplace_back(env);
    for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/dejavu/DejaVuSans.ttf",
                          "/usr/share/fonts/TTF/DejaVuSans.ttf", "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
                          "/usr/local/share/fonts/DejaVuSans.ttf"})
      candidates.emplace_back(p);
    for (const auto& path : candidates) {
      std::ifstream in(path, std::ios::binary);
      if (!in) continue;
      std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (bytes.size() < 12) continue;
      const int offset = stbtt_GetFontOffsetForIndex(bytes.data(), 0);
      if (offset < 0) continue;
      f.data = std::move(bytes);
      if (!stbtt_InitFont(&f.info, f.data.data(), offset)) {
        f.data.clear();
        continue;
      }
      stbtt_GetFontVMetrics(&f.info, &f.ascent, &f.descent, &f.lineGap);
      f.path = path;
      f.ok = true;
      return;
    }
  });
  return f;
}

// A glyph rasterised at one size and sub-pixel shift, cached: legends are
// redrawn with the same few characters.
struct Glyph {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  std::vector<unsigned char> alpha;
};

std::mutex cacheMutex;
std::map<std::tuple<char32_t, int, int>, Glyph> glyphCache;

const Glyph& glyph(const Font& f, char32_t cp, int pixelHeight, int shiftQuarter) {
  std::lock_guard lock(cacheMutex);
  auto key = std::make_tuple(cp, pixelHeight, shiftQuarter);
  auto it = glyphCache.find(key);
  if (it != glyphCache.end()) return it->second;
  Glyph g;
  const float s = stbtt_ScaleForPixelHeight(&f.info, static_cast<float>(pixelHeight));
  const float shift = shiftQuarter * 0.25f;
  int x0, y0, x1, y1;
  stbtt_GetCodepointBitmapBoxSubpixel(&f.info, static_cast<int>(cp), s, s, shift, 0.0f, &x0, &y0, &x1, &y1);
  g.x0 = x0;
  g.y0 = y0;
  g.w = std::max(0, x1 - x0);
  g.h = std::max(0, y1 - y0);
  g.alpha.assign(static_cast<std::size_t>(g.w) * g.h, 0);
  if (g.w > 0 && g.h > 0)
    stbtt_MakeCodepointBitmapSubpixel(&f.info, g.alpha.data(), g.w, g.h, g.w, s, s, shift, 0.0f, static_cast<int>(cp));
  return glyphCache.emplace(key, std::move(g)).first->second;
}

std::vector<std::vector<char32_t>> splitLines(std::string_view text) {
  std::vector<std::vector<char32_t>> lines(1);
  for (char32_t cp : decodeUtf8(text)) {
    if (cp == U'\n') lines.emplace_back();
    else if (cp != U'\r') lines.back().push_back(cp);
  }
  return lines;
}

// The code point the font draws for `cp` (a missing glyph falls back to '?').
char32_t available(const Font& f, char32_t cp) {
  if (cp == U' ' || stbtt_FindGlyphIndex(&f.info, static_cast<int>(cp)) != 0) return cp;
  return U'?';
}

// --- TrueType ---------------------------------------------------------------

float scaleTT(const Font& f, int scale) {
  return stbtt_ScaleForPixelHeight(&f.info, static_cast<float>(kTextPixelHeight * scale));
}

float lineWidthTT(const Font& f, const std::vector<char32_t>& line, int scale) {
  const float s = scaleTT(f, scale);
  float x = 0.0f;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char32_t cp = available(f, line[i]);
    int advance, lsb;
    stbtt_GetCodepointHMetrics(&f.info, static_cast<int>(cp), &advance, &lsb);
    x += advance * s;
    if (i + 1 < line.size())
      x += s * stbtt_GetCodepointKernAdvance(&f.info, static_cast<int>(cp), static_cast<int>(available(f, line[i + 1])));
  }
  return x;
}

void drawLineTT(const Font& f, Image& image, glm::ivec2 topLeft, const std::vector<char32_t>& line, glm::vec4 color,
                int scale) {
  const float s = scaleTT(f, scale);
  const int pixelHeight = kTextPixelHeight * scale;
  const int baseline = topLeft.y + static_cast<int>(std::lround(f.ascent * s));
  float x = static_cast<float>(topLeft.x);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char32_t cp = available(f, line[i]);
    const float fx = std::floor(x);
    const int quarter = std::clamp(static_cast<int>((x - fx) * 4.0f), 0, 3);
    const Glyph& g = glyph(f, cp, pixelHeight, quarter);
    const int gx = static_cast<int>(fx) + g.x0, gy = baseline + g.y0;
    for (int yy = 0; yy < g.h; ++yy)
      for (int xx = 0; xx < g.w; ++xx) {
        const unsigned char a = g.alpha[static_cast<std::size_t>(yy) * g.w + xx];
        if (a) blendPixel(image, gx + xx, gy + yy, color, a / 255.0f);
      }
    int advance, lsb;
    stbtt_GetCodepointHMetrics(&f.info, static_cast<int>(cp), &advance, &lsb);
    x += advance * s;
    if (i + 1 < line.size())
      x += s * stbtt_GetCodepointKernAdvance(&f.info, static_cast<int>(cp), static_cast<int>(available(f, line[i + 1])));
  }
}

// --- built-in bitmap fallback (stb_easy_font, ASCII) -------------------------

std::string toAscii(const std::vector<char32_t>& line) {
  std::string s;
  for (char32_t cp : line) {
    if (cp == 0x2212 || cp == 0x2013 || cp == 0x2014) s += '-';
    else if (cp == 0x2026) s += "...";
    else if (cp >= 32 && cp < 127) s += static_cast<char>(cp);
    else s += '?';
  }
  return s;
}

// stb_easy_font glyphs are ~7 units tall in a 12-unit line; at scale 1 one
// unit is one pixel, which fits the 13-pixel line height.
int lineWidthEasy(const std::vector<char32_t>& line, int scale) {
  std::string s = toAscii(line);
  if (s.empty()) return 0;
  return stb_easy_font_width(s.data()) * scale;
}

void drawLineEasy(Image& image, glm::ivec2 topLeft, const std::vector<char32_t>& line, glm::vec4 color, int scale) {
  std::string s = toAscii(line);
  if (s.empty()) return;
  std::vector<char> buffer(s.size() * 300 + 1000);
  const int quads = stb_easy_font_print(0.0f, 0.0f, s.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
  struct Vertex {
    float x, y, z;
    unsigned char c[4];
  };
  const auto* v = reinterpret_cast<const Vertex*>(buffer.data());
  const int top = topLeft.y + 3 * scale;  // centre the 7-unit glyphs in the line
  for (int q = 0; q < quads; ++q) {
    const Vertex* quad = v + 4 * q;
    const int x0 = static_cast<int>(std::lround(quad[0].x)), y0 = static_cast<int>(std::lround(quad[0].y));
    const int x1 = static_cast<int>(std::lround(quad[2].x)), y1 = static_cast<int>(std::lround(quad[2].y));
    fillRect(image, {topLeft.x + x0 * scale, top + y0 * scale}, {(x1 - x0) * scale, (y1 - y0) * scale}, color);
  }
}

}  // namespace

bool hasTrueTypeFont() { return font().ok; }

std::string fontName() {
  const Font& f = font();
  return f.ok ? "DejaVu Sans (" + f.path + ")" : std::string("built-in bitmap font");
}

glm::ivec2 textSize(std::string_view text, int scale) {
  scale = std::max(scale, 1);
  const Font& f = font();
  const auto lines = splitLines(text);
  int width = 0;
  for (const auto& line : lines)
    width = std::max(width, f.ok ? static_cast<int>(std::ceil(lineWidthTT(f, line, scale))) : lineWidthEasy(line, scale));
  return {width, static_cast<int>(lines.size()) * kTextPixelHeight * scale};
}

void drawText(Image& image, glm::ivec2 topLeft, std::string_view text, glm::vec4 color, int scale) {
  scale = std::max(scale, 1);
  const Font& f = font();
  const auto lines = splitLines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const glm::ivec2 origin = topLeft + glm::ivec2(0, static_cast<int>(i) * kTextPixelHeight * scale);
    if (f.ok) drawLineTT(f, image, origin, lines[i], color, scale);
    else drawLineEasy(image, origin, lines[i], color, scale);
  }
}

}  // namespace voxflow::draw
