#include "voxflow/sortlast/compositing.h"

#include <algorithm>
#include <limits>

namespace voxflow::sortlast {
namespace {

// One pixel: the front one and the back one, in that order.
void combinePixel(glm::vec4& color, float& key, glm::vec4 frontColor, float frontKey, glm::vec4 backColor,
                  float backKey, CompositeOp op) {
  switch (op) {
    case CompositeOp::Max: {
      const bool back = backKey > frontKey;  // a tie keeps the front
      color = back ? backColor : frontColor;
      key = back ? backKey : frontKey;
      return;
    }
    case CompositeOp::Min: {
      const bool back = backKey < frontKey;
      color = back ? backColor : frontColor;
      key = back ? backKey : frontKey;
      return;
    }
    case CompositeOp::NearestDepth: {
      const bool back = backKey < frontKey;
      color = back ? backColor : frontColor;
      key = back ? backKey : frontKey;
      return;
    }
    case CompositeOp::Over:
      color = frontColor + (1.0f - frontColor.a) * backColor;
      key = frontKey < 1.0f ? frontKey : backKey;
      return;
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
  Rect r{glm::ivec2(std::numeric_limits<int>::max()), glm::ivec2(std::numeric_limits<int>::min())};
  for (int y = region.lo.y; y < region.hi.y; ++y)
    for (int x = region.lo.x; x < region.hi.x; ++x)
      if (!isEmptyPixel(layer, layer.at(x, y), op)) {
        r.lo = glm::min(r.lo, glm::ivec2(x, y));
        r.hi = glm::max(r.hi, glm::ivec2(x + 1, y + 1));
      }
  return r.empty() ? Rect{} : r;
}

Piece cut(const Layer& layer, const Rect& rect) {
  Piece p;
  p.rect = rect;
  if (rect.empty()) return p;
  p.color.reserve(rect.pixels());
  p.key.reserve(rect.pixels());
  for (int y = rect.lo.y; y < rect.hi.y; ++y)
    for (int x = rect.lo.x; x < rect.hi.x; ++x) {
      p.color.push_back(layer.color[layer.at(x, y)]);
      p.key.push_back(layer.key[layer.at(x, y)]);
    }
  return p;
}

void combine(Layer& layer, const Piece& piece, CompositeOp op, bool pieceInFront) {
  if (piece.rect.empty()) return;
  const Rect& r = piece.rect;
  std::size_t k = 0;
  for (int y = r.lo.y; y < r.hi.y; ++y)
    for (int x = r.lo.x; x < r.hi.x; ++x, ++k) {
      const std::size_t i = layer.at(x, y);
      const glm::vec4 c = layer.color[i];
      const float key = layer.key[i];
      if (pieceInFront) combinePixel(layer.color[i], layer.key[i], piece.color[k], piece.key[k], c, key, op);
      else combinePixel(layer.color[i], layer.key[i], c, key, piece.color[k], piece.key[k], op);
    }
}

}  // namespace voxflow::sortlast
