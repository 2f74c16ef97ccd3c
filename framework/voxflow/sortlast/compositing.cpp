#include "voxflow/sortlast/compositing.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace voxflow::sortlast {
namespace {

static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "a layer's colours are rows of 4 floats a pixel");

// One pixel: the front one and the back one, in that order. A template, so
// that the mode is chosen once per piece, not once per pixel.
template <CompositeOp op>
void combinePixel(glm::vec4& color, float& key, glm::vec4 frontColor, float frontKey, glm::vec4 backColor,
                  float backKey) {
  if constexpr (op == CompositeOp::Over) {
    color = frontColor + (1.0f - frontColor.a) * backColor;
    key = frontKey < 1.0f ? frontKey : backKey;
  } else {
    // Max: the greater wins; Min and NearestDepth: the smaller. A tie keeps the front.
    const bool back = op == CompositeOp::Max ? backKey > frontKey : backKey < frontKey;
    color = back ? backColor : frontColor;
    key = back ? backKey : frontKey;
  }
}

template <CompositeOp op>
void combineAll(Layer& layer, const Rect& r, const float* data, bool pieceInFront) {
  const float* d = data;                                              // colours
  const float* k = d + static_cast<std::size_t>(r.pixels()) * 4;      // keys
  for (int y = r.lo.y; y < r.hi.y; ++y) {
    std::size_t i = layer.at(r.lo.x, y);
    for (int x = r.lo.x; x < r.hi.x; ++x, ++i, d += 4, ++k) {
      const glm::vec4 pc(d[0], d[1], d[2], d[3]);
      const glm::vec4 c = layer.color[i];
      const float key = layer.key[i];
      if (pieceInFront) combinePixel<op>(layer.color[i], layer.key[i], pc, *k, c, key);
      else combinePixel<op>(layer.color[i], layer.key[i], c, key, pc, *k);
    }
  }
}

}  // namespace

float emptyKey(CompositeOp op) {
  switch (op) {
    case CompositeOp::Max: return -std::numeric_limits<float>::infinity();
    case CompositeOp::Min: return std::numeric_limits<float>::infinity();
    case CompositeOp::NearestDepth:
    case CompositeOp::Over: return 1.0f;
  }
  return 1.0f;
}

Layer::Layer(glm::ivec2 s, CompositeOp op)
    : size(s),
      color(static_cast<std::size_t>(s.x) * s.y, glm::vec4(0.0f)),
      key(static_cast<std::size_t>(s.x) * s.y, emptyKey(op)) {}

bool isEmptyPixel(const Layer& layer, std::size_t i, CompositeOp op) {
  return layer.key[i] == emptyKey(op) && layer.color[i] == glm::vec4(0.0f);
}

Rect visibleRect(const Layer& layer, const Rect& region, CompositeOp op) {
  // Per row, the first non-empty pixel from the left and the last from the
  // right: a full layer costs two pixels a row, an empty row one pass.
  Rect r{glm::ivec2(std::numeric_limits<int>::max()), glm::ivec2(std::numeric_limits<int>::min())};
  for (int y = region.lo.y; y < region.hi.y; ++y) {
    const std::size_t row = layer.at(0, y);
    int first = region.lo.x;
    while (first < region.hi.x && isEmptyPixel(layer, row + first, op)) ++first;
    if (first == region.hi.x) continue;
    int last = region.hi.x - 1;
    while (isEmptyPixel(layer, row + last, op)) --last;  // stops at `first` at the latest
    r.lo = glm::min(r.lo, glm::ivec2(first, y));
    r.hi = glm::max(r.hi, glm::ivec2(last + 1, y + 1));
  }
  return r.empty() ? Rect{} : r;
}

Piece cut(const Layer& layer, const Rect& rect) {
  Piece p;
  p.rect = rect;
  if (rect.empty()) return p;
  const std::size_t pixels = static_cast<std::size_t>(rect.pixels());
  const std::size_t width = static_cast<std::size_t>(rect.hi.x - rect.lo.x);
  p.data.resize(pixels * 5);
  float* colors = p.data.data();
  float* keys = colors + pixels * 4;
  for (int y = rect.lo.y; y < rect.hi.y; ++y, colors += 4 * width, keys += width) {
    const std::size_t i = layer.at(rect.lo.x, y);
    std::memcpy(colors, &layer.color[i].r, width * sizeof(glm::vec4));
    std::memcpy(keys, &layer.key[i], width * sizeof(float));
  }
  return p;
}

void combine(Layer& layer, const Rect& rect, const float* data, CompositeOp op, bool pieceInFront) {
  if (rect.empty()) return;
  switch (op) {
    case CompositeOp::Max: return combineAll<CompositeOp::Max>(layer, rect, data, pieceInFront);
    case CompositeOp::Min: return combineAll<CompositeOp::Min>(layer, rect, data, pieceInFront);
    case CompositeOp::NearestDepth: return combineAll<CompositeOp::NearestDepth>(layer, rect, data, pieceInFront);
    case CompositeOp::Over: return combineAll<CompositeOp::Over>(layer, rect, data, pieceInFront);
  }
}

void combine(Layer& layer, const Piece& piece, CompositeOp op, bool pieceInFront) {
  combine(layer, piece.rect, piece.data.data(), op, pieceInFront);
}

}  // namespace voxflow::sortlast
