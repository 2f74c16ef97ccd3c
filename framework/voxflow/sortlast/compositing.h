#pragma once
// Sort-last rendering, step 3: combining the ranks' pictures of one frame.
// Each rank's layer holds, per pixel, premultiplied RGBA and a key:
//   Max (MIP)           key = the ray's maximum value; the greater wins. A
//                       commutative max needs no order; a tie keeps the pixel
//                       seen first, as one ray keeps its first maximum.
//   Min (MinIP)         key = the minimum; the smaller wins.
//   NearestDepth (iso)  key = the normalised depth; the nearer wins.
//   Over (DVR)          front over back, c = f + (1 - f.a) b: associative but
//                       not commutative, so the layers go in visibility order.
//                       key = depth; the front-most layer with a depth keeps it.
// A pixel with nothing (emptyKey, colour 0) changes nothing, so a rank sends
// only the rectangle around what it saw, and nothing when it saw nothing.
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow::sortlast {

enum class CompositeOp { Max, Min, NearestDepth, Over };

// Pixels [lo, hi) (x right, y down); an empty rectangle has no pixels.
struct Rect {
  glm::ivec2 lo{0};
  glm::ivec2 hi{0};
  bool empty() const { return hi.x <= lo.x || hi.y <= lo.y; }
  long long pixels() const { return empty() ? 0 : static_cast<long long>(hi.x - lo.x) * (hi.y - lo.y); }
  bool operator==(const Rect&) const = default;
};

// The key of a pixel that saw nothing.
float emptyKey(CompositeOp op);

struct Layer {
  glm::ivec2 size{0};
  std::vector<glm::vec4> color;  // premultiplied, rows top to bottom
  std::vector<float> key;

  Layer() = default;
  Layer(glm::ivec2 size, CompositeOp op);  // every pixel empty
  std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * size.x + x; }
};

// Bytes a pixel takes in a message: RGBA and the key, 32-bit floats.
inline constexpr std::size_t kBytesPerPixel = 5 * sizeof(float);

bool isEmptyPixel(const Layer& layer, std::size_t i, CompositeOp op);
// The smallest rectangle within `region` holding every non-empty pixel.
Rect visibleRect(const Layer& layer, const Rect& region, CompositeOp op);

// A rectangle of pixels cut out of a layer: what one message carries, as
// it goes over the wire: first the colours (r, g, b, a per pixel, rows top
// to bottom), then the keys (one per pixel, in the same order). The layer
// keeps its colours and keys apart in the same way, so a sender can send a
// rectangle straight from its layer (an MPI type of its two parts) and
// cutting one is two row copies.
struct Piece {
  Rect rect;
  std::vector<float> data;
  std::size_t bytes() const { return data.size() * sizeof(float); }
};
Piece cut(const Layer& layer, const Rect& rect);

// Combines `piece` into `layer` where they overlap. pieceInFront says, for
// Over (and for ties of the others), whether the piece is seen before what
// the layer holds.
void combine(Layer& layer, const Piece& piece, CompositeOp op, bool pieceInFront);
// The same for a piece's data held elsewhere (`data`: rect.pixels() * 5
// floats in a Piece's order), e.g. a receive buffer used again each round.
void combine(Layer& layer, const Rect& rect, const float* data, CompositeOp op, bool pieceInFront);

}  // namespace voxflow::sortlast
