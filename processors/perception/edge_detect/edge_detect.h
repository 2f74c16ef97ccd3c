#pragma once
// EdgeDetect: image-based edge detection on a rendered image (paper §3):
// "we use an image based edge detection by applying an appropriate filter
// kernel. Thus we receive the silhouettes [...] We use an edge threshold (by
// considering the lengths of gradients) to show only edges exceeding a
// certain thickness."
//
// 0. With `smoothing` > 0 the channel is first blurred by a Gaussian of
//    that standard deviation (pixels): speckle of a noisy scan's coverage
//    then no longer reaches the threshold (off by default).
// 1. The chosen channel (luminance of the premultiplied colour, i.e. as seen
//    over black; alpha; or depth) is convolved with the kernel's x and y
//    derivative masks (Sobel, Scharr or Prewitt), normalised so that a unit
//    step between two pixels gives a gradient length of 0.5 on both of them
//    (Sobel /8, Scharr /32, Prewitt /6); the border is clamped.
// 2. Pixels whose gradient length is at least `threshold` are edge pixels.
// 3. With `thin` (default), non-maximum suppression along the gradient keeps
//    one pixel across each edge (the one on the brighter / nearer side for
//    a step: the object's own outermost pixel), so widths are controllable.
// 3b. With `min_length` > 0, edge fragments (8-connected sets of edge
//    pixels) of fewer pixels are dropped: what noise leaves after smoothing
//    is short, a real boundary long (off by default).
// 3c. Edge pixels outside `region` (a rectangle in fractions of the image,
//    from its top-left corner) are dropped, and nothing is drawn outside
//    it: a region of interest around the heart keeps the chest wall's and
//    the fat's edges off the still. Fragments are measured before the cut,
//    so a long boundary crossing the region's border keeps its inner part.
// 4. The edge pixels are dilated to `thickness` pixels: a pixel's coverage
//    is clamp(thickness/2 + 0.5 - d, 0, 1), d its distance to the nearest
//    edge pixel (thickness 1 = the edge pixels alone; 3 = three pixels wide).
//
// Output: `color` (straight RGBA) times the coverage, premultiplied, over a
// transparent background, so it composes over other images; depth is the
// nearest source depth around the edge (so edges take part in depth tests),
// 1 elsewhere; the depth range is the input's.
//
// Inport: image (Image).  Outport: image (Image).
// Properties: kernel (sobel|scharr|prewitt), channel (luminance|alpha|depth),
//   threshold (0..4, default 0.1), color (default white), thickness (px,
//   1..32, default 1), thin (bool, default true), smoothing (Gaussian sigma
//   in px, 0..8, default 0 = none), min_length (px, 0..4096, default 0 = keep all),
//   region (x0, y0, x1, y1 in fractions of the image, top-left origin;
//   default the whole image; an empty one is refused).
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

struct EdgeSettings {
  enum class Kernel { Sobel, Scharr, Prewitt };
  enum class Channel { Luminance, Alpha, Depth };
  Kernel kernel = Kernel::Sobel;
  Channel channel = Channel::Alpha;
  float threshold = 0.1f;
  glm::vec4 color{1.0f};  // straight RGBA
  float thickness = 1.0f;
  bool thin = true;
  float smoothing = 0.0f;  // Gaussian sigma (px) of the channel; 0: none
  int minLength = 0;       // smallest fragment kept (edge pixels); 0: all
  glm::vec4 region{0.0f, 0.0f, 1.0f, 1.0f};  // (x0, y0, x1, y1), fractions of the image, top-left origin
};

// The pixels of a `width` x `height` image whose centres lie in `region`
// (as EdgeSettings::region): (first x, first y, last x + 1, last y + 1).
// Throws when the region is empty (x0 >= x1 or y0 >= y1), naming it.
glm::ivec4 regionPixels(glm::vec4 region, int width, int height);
// Whether `region` is the whole image (no cut).
inline bool isWholeImage(glm::vec4 region) { return region == glm::vec4(0.0f, 0.0f, 1.0f, 1.0f); }

// The normalised gradient length of the chosen channel at every pixel (row-major).
std::vector<float> gradientMagnitude(const Image& image, const EdgeSettings& settings);
// The edge image described above.
Image detectEdges(const Image& image, const EdgeSettings& settings);

class EdgeDetect : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  EdgeDetect();

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ImageInport in_{"image", "A rendered image"};
  ImageOutport out_{"image", "Its edges in the edge colour, transparent elsewhere"};
  OptionProperty kernel_{"kernel", "Kernel", {{"sobel", "Sobel"}, {"scharr", "Scharr"}, {"prewitt", "Prewitt"}}, "sobel"};
  OptionProperty channel_{"channel", "Channel",
                          {{"luminance", "Luminance"}, {"alpha", "Alpha (silhouette)"}, {"depth", "Depth"}}, "alpha"};
  FloatProperty threshold_{"threshold", "Threshold (gradient length)", 0.1f, 0.0f, 4.0f};
  ColorProperty color_{"color", "Edge colour", glm::vec4(1.0f)};
  FloatProperty thickness_{"thickness", "Thickness (px)", 1.0f, 1.0f, 32.0f};
  BoolProperty thin_{"thin", "Thin to one pixel first", true};
  FloatProperty smoothing_{"smoothing", "Pre-filter: Gaussian sigma (px)", 0.0f, 0.0f, 8.0f};
  IntProperty minLength_{"min_length", "Shortest edge fragment kept (px)", 0, 0, 4096};
  Vec4Property region_{"region", "Region (x0, y0, x1, y1)", {0.0f, 0.0f, 1.0f, 1.0f}, glm::vec4(0.0f),
                       glm::vec4(1.0f)};
};

}  // namespace voxflow
