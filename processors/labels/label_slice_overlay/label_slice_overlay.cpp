#include "labels/label_slice_overlay/label_slice_overlay.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace voxflow {
namespace {

constexpr std::uint32_t kOutside = std::numeric_limits<std::uint32_t>::max();

int axisIndex(SliceSettings::Axis a) {
  // The grid axis across the slice: the one neither along u nor along v.
  return 3 - sliceUAxis(a) - sliceVAxis(a);
}

}  // namespace

Image overlayLabels(const Volume& labels, const LabelStyles& styles, const SliceSettings& slice,
                    const LabelOverlaySettings& settings, const Image* under, glm::ivec2 size) {
  const glm::ivec3 dims = labels.dimensions();
  if (under) size = under->size();
  const int u = sliceUAxis(slice.axis), v = sliceVAxis(slice.axis), w = axisIndex(slice.axis);
  if (size.x <= 0 || size.y <= 0) size = {dims[u], dims[v]};
  const int k = sliceIndex(labels, slice);

  // The voxel under every pixel (none beyond the slice's rectangle): the
  // voxel containing the pixel centre's point of the slice. A pixel is
  // inside where modelPointAt does not clamp, i.e. maps back onto itself.
  const std::size_t count = static_cast<std::size_t>(size.x) * size.y;
  std::vector<std::optional<glm::ivec3>> voxelOf(count);
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const glm::vec2 pixel(x + 0.5f, y + 0.5f);
      const glm::vec3 m = modelPointAt(labels, slice, size, pixel);
      const glm::vec2 back = pixelAt(labels, slice, size, m);
      if (std::abs(back.x - pixel.x) > 0.01f || std::abs(back.y - pixel.y) > 0.01f) continue;
      glm::ivec3 voxel;
      voxel[u] = std::clamp(static_cast<int>(std::floor(m[u] * dims[u])), 0, dims[u] - 1);
      voxel[v] = std::clamp(static_cast<int>(std::floor(m[v] * dims[v])), 0, dims[v] - 1);
      voxel[w] = k;
      voxelOf[static_cast<std::size_t>(y) * size.x + x] = voxel;
    }

  // The offsets within the outline width (a disc), nearest first is not
  // needed: any different neighbour makes the pixel an outline pixel.
  std::vector<glm::ivec2> disc;
  const int r = settings.outlineWidth;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if ((dx != 0 || dy != 0) && dx * dx + dy * dy <= r * r) disc.push_back({dx, dy});

  Image out = under ? *under : Image(size.x, size.y);
  if (!under) {
    const float extentW = labels.worldExtent()[w];
    out.setDepthRange({0.0f, extentW > 0.0f ? extentW : 1.0f});
  }
  const float sliceDepth = (k + 0.5f) / static_cast<float>(dims[w]);
  // Layer by layer (overlapping segments, label_table.h), each over the last.
  std::vector<std::uint32_t> label(count);
  for (int layer = 0; layer < labels.channels(); ++layer) {
    for (std::size_t i = 0; i < count; ++i) {
      const double value = voxelOf[i] ? labels.valueAt(voxelOf[i]->x, voxelOf[i]->y, voxelOf[i]->z, layer) : -1.0;
      label[i] = value < 0.0 ? kOutside : static_cast<std::uint32_t>(value);
    }
    auto opacityOf = [&](std::uint32_t value) -> std::pair<const LabelStyle*, float> {
      const LabelStyle* s = value == kOutside ? nullptr : styles.find(value, layer);
      return {s, s ? styles.effectiveOpacity(*s, settings.contextOpacity) : 0.0f};
    };
    for (int y = 0; y < size.y; ++y)
      for (int x = 0; x < size.x; ++x) {
        const std::uint32_t here = label[static_cast<std::size_t>(y) * size.x + x];
        const auto [style, opacity] = opacityOf(here);
        if (!style || opacity <= 0.0f) continue;
        bool edge = false;
        for (const glm::ivec2 d : disc) {
          const int qx = x + d.x, qy = y + d.y;
          // Beyond the image counts as beyond the slice.
          if (qx < 0 || qy < 0 || qx >= size.x || qy >= size.y ||
              label[static_cast<std::size_t>(qy) * size.x + qx] != here) {
            edge = true;
            break;
          }
        }
        const float a = opacity * (edge ? 1.0f : settings.fillOpacity);
        if (a <= 0.0f) continue;
        glm::vec4& c = out.color(x, y);
        c = glm::vec4(style->color * a, a) + (1.0f - a) * c;  // premultiplied "over"
        if (!under) out.depth(x, y) = sliceDepth;
      }
  }
  return out;
}

const ProcessorInfo LabelSliceOverlay::processorInfo{
    "LabelSliceOverlay", "Label Slice Overlay", "Rendering",
    "Draws a label map's slice over a slice view: each label filled in its colour and outlined in pixels, "
    "sampled nearest, for slice views and mosaics."};

LabelSliceOverlay::LabelSliceOverlay() : Processor(processorInfo) {
  addPort(imageIn_);
  addPort(labelsIn_);
  addPort(imageOut_);
  for (Property* p : std::initializer_list<Property*>{&axis_, &slice_, &position_, &keepAspect_, &region_,
                                                      &fillOpacity_, &outlineWidth_, &labelSettings_,
                                                      &contextOpacity_})
    addProperty(*p);
  // As the SliceRenderer's properties of the same ids, so the two can be linked.
  axis_.document("The grid axis the slice is perpendicular to: axial is constant z (x right, y up), coronal constant "
                 "y (x right, z up), sagittal constant x (y right, z up); link it to the SliceRenderer's.");
  slice_.document("The slice's index along the axis (clamped to the grid); -1 uses position instead.");
  position_.document("Where the slice lies along its axis while slice is -1: 0 the first slice, 1 the last.",
                     "fraction of the extent (0..1)");
  keepAspect_.document("On: the slice keeps its physical shape (the voxel spacing), centred with transparent "
                       "margins; off: stretched to fill the image.");
  region_.document("The part of the slice to show, as (u0, v0, u1, v1) in the slice's own axes (u to the right, v "
                   "up), enlarged to fit the image.",
                   "fraction of the slice (0..1)");
  fillOpacity_.document("Opacity of each label's fill over the picture beneath (0: outlines only).", "opacity (0..1)");
  outlineWidth_.document("Width of the opaque outline drawn just inside each label's boundary (0: none).", "px");
  contextOpacity_.document("While any label is highlighted, the fill opacity of every other label (its outline "
                           "stays).",
                           "opacity (0..1)");
}

void LabelSliceOverlay::process(EvaluationContext&) {
  const std::shared_ptr<const Volume> labels = labelsIn_.data();
  if (!labels) throw std::runtime_error("no label map");
  const std::string where = "LabelSliceOverlay 'label_settings'";
  if (presentVolume_.lock() != labels || !present_) {
    // Forgotten first: a volume that is no label map lists no labels.
    present_.reset();
    labelSettings_.setAvailable(nullptr);
    present_ = std::make_shared<const LabelTable>(LabelStyles::presentLabels(*labels, where));
    presentVolume_ = labels;
    labelSettings_.setAvailable(present_);
  }
  const LabelStyles styles(*present_, labelSettings_.get(), where);
  SliceSettings s;
  s.axis = axis_.is("coronal") ? SliceSettings::Axis::Coronal
           : axis_.is("sagittal") ? SliceSettings::Axis::Sagittal
                                  : SliceSettings::Axis::Axial;
  s.slice = slice_.get();
  s.position = position_.get();
  s.keepAspect = keepAspect_.get();
  s.region = region_.get();
  const std::shared_ptr<const Image> under = imageIn_.isConnected() ? imageIn_.data() : nullptr;
  const LabelOverlaySettings o{fillOpacity_.get(), outlineWidth_.get(), contextOpacity_.get()};
  imageOut_.setData(std::make_shared<const Image>(
      overlayLabels(*labels, styles, s, o, under.get(), imageOut_.requestedSize())));
}

}  // namespace voxflow
