#pragma once
// The colour coding of depth used by the DepthCrosshair (paper section 4.1)
// and read back by the DepthLegend, as plain functions, so it can be tested
// without a network. In the core library: both processors (and plugins) use
// the one copy.
//
// Depth is the Image's linear normalised depth: 0 nearest, 1 farthest,
// exactly 1.0 = background. Every mapping returns a gradient position
// t in [0,1], and t = 0 (the START of the gradient) is always the NEAREST
// depth: bright red on red->black, red on the rainbow.
//
// Absolute mapping: t = depth. The same colour always means the same depth.
//
// Relative mapping (paper: "count the number of different depth values ...
// divide the available color interval into the same number of
// subintervals"):
//   1. The depths under both lines of the cross-hair (background excluded)
//      are sorted and grouped into "distinct depths": a sorted value starts a
//      new group when it lies more than `tolerance` beyond the previous one
//      (single linkage). The continuous surface of one vessel forms one
//      group; two vessels further apart than the tolerance form two.
//   2. With n groups the gradient is split into n equal sub-intervals; group
//      i (by rank, nearest first) gets [i/n, (i+1)/n].
//   3. Inside its interval a depth keeps its order: t = (i + s * f) / n with
//      f = (d - lo_i) / (hi_i - lo_i) (f = 0 for a single-valued group) and
//      s = `spread` in [0,1], the part of its interval a group's own extent
//      uses. s = 1 fills the interval (the far edge of one vessel then has
//      the colour of the next vessel's nearest point); s = 0 gives one
//      colour per distinct depth (Voreen's rounding); the default 0.5 keeps
//      the order inside a vessel and a clear step between vessels.
//   4. The used part [0, t_max] is stretched to [0, 1], so the nearest depth
//      is the gradient's start and the farthest its end. The paper's example
//      0.7, 0.9, 0.8 on red->black gives t = 0, 1, 0.5: 0.7 bright red, 0.8
//      dark red, 0.9 black.
// The coding is valid for one cursor position only: moving the cursor
// changes the set of depths and so the intervals.
#include <optional>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/properties/transfer_function.h"

namespace voxflow::depth {

// A group of depths within the tolerance of each other ("one distinct depth").
struct DepthGroup {
  float nearest = 0.0f;  // lo: smallest normalised depth of the group
  float farthest = 0.0f; // hi
  int count = 0;         // how many samples fell into it
  float tStart = 0.0f;   // gradient position of `nearest`
  float tEnd = 0.0f;     // gradient position of `farthest`
};

// Groups the depths below 1.0 (background excluded); sorted, nearest first.
std::vector<DepthGroup> groupDepths(std::vector<float> depths, float tolerance);

class RelativeMapping {
 public:
  RelativeMapping() = default;
  // From the depths under the cross-hair; `spread` as in step 3 above.
  RelativeMapping(std::vector<float> depths, float tolerance, float spread = 0.5f);

  const std::vector<DepthGroup>& groups() const { return groups_; }
  // The gradient position of `depth`. A depth that falls in no group (it
  // was not among the depths the mapping was built from) gets the position
  // of the nearest group edge; an empty mapping returns `depth`.
  float map(float depth) const;

 private:
  std::vector<DepthGroup> groups_;
  float spread_ = 0.5f;
  float stretch_ = 1.0f;  // 1 / t_max
  float raw(std::size_t group, float depth) const;
};

// The built-in gradients, nearest first.
enum class Gradient { RedBlack, Rainbow, Custom };
std::optional<Gradient> gradientFromName(std::string_view name);
// red-black: (1,0,0) -> (0,0,0). rainbow (paper section 5.2): red, green,
// yellow, blue at t = 0, 1/3, 2/3, 1.
TransferFunction gradientFunction(Gradient g, const TransferFunction& custom);
// Opaque RGB of the gradient at t (the function's alpha is ignored: the
// cross-hair is drawn opaque).
glm::vec4 gradientColor(const TransferFunction& gradient, float t);

}  // namespace voxflow::depth
