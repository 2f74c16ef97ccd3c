#include "base/image_mosaic/image_mosaic.h"

#include <algorithm>
#include <cmath>

#include "voxflow/image/image_rules.h"
#include "voxflow/graph/event.h"

namespace voxflow {

std::optional<int> MosaicLayout::cellAt(glm::vec2 p) const {
  if (count <= 0 || cell.x <= 0 || cell.y <= 0 || p.x < 0.0f || p.y < 0.0f) return std::nullopt;
  const int cx = static_cast<int>(std::floor(p.x / (cell.x + spacing)));
  const int cy = static_cast<int>(std::floor(p.y / (cell.y + spacing)));
  if (cx >= columns || cy >= rows) return std::nullopt;
  const glm::vec2 local = p - glm::vec2(origin(cy * columns + cx));
  if (local.x >= cell.x || local.y >= cell.y) return std::nullopt;  // in the spacing
  const int index = cy * columns + cx;
  if (index >= count) return std::nullopt;
  return index;
}

MosaicLayout mosaicLayout(glm::ivec2 size, int count, int columns, int spacing) {
  MosaicLayout l;
  l.count = count;
  l.spacing = std::max(spacing, 0);
  const int n = std::max(count, 1);
  l.columns = columns > 0 ? columns : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  l.columns = std::max(1, std::min(l.columns, n));
  l.rows = (n + l.columns - 1) / l.columns;
  l.cell = {std::max(0, (size.x - (l.columns - 1) * l.spacing) / l.columns),
            std::max(0, (size.y - (l.rows - 1) * l.spacing) / l.rows)};
  return l;
}

const ProcessorInfo ImageMosaic::processorInfo{
    "ImageMosaic", "Image Mosaic", "Image Operation",
    "Lays out any number of images in a grid (a checker-board of slices), asks each for its cell's size and "
    "routes mouse events to the cell under the cursor."};

ImageMosaic::ImageMosaic() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(columns_);
  addProperty(spacing_);
  addProperty(background_);
  columns_.document(
      "Cells per row, in connection order left to right; the rows follow from the number of inputs. 0 picks "
      "ceil(sqrt(inputs)), a near-square grid. More columns make narrower cells; each input is asked for its "
      "cell's size.");
  spacing_.document("The gap between neighbouring cells, in the background colour; it comes off the cells' size.",
                    "px");
  background_.document(
      "Colour of the gaps, of empty cells and of the margins of an input scaled to fit its cell (straight RGBA; the "
      "default is transparent, so the mosaic composes over other images).");
}

MosaicLayout ImageMosaic::layout(glm::ivec2 size) const {
  return mosaicLayout(size, static_cast<int>(in_.connections().size()), columns_.get(), spacing_.get());
}

void ImageMosaic::updateRequestedSizes() {
  const glm::ivec2 size = out_.requestedSize();
  in_.setRequestedSize(size.x > 0 && size.y > 0 ? layout(size).cell : glm::ivec2(0));
}

void ImageMosaic::process(EvaluationContext&) {
  const auto images = in_.allData();
  glm::ivec2 size = out_.requestedSize();
  if (size.x <= 0 || size.y <= 0) {
    // Nobody asks: a grid of the largest input.
    glm::ivec2 largest(1);
    for (const auto& img : images) largest = glm::max(largest, img->size());
    const MosaicLayout probe = mosaicLayout(largest, static_cast<int>(images.size()), columns_.get(), 0);
    size = {probe.columns * largest.x + (probe.columns - 1) * spacing_.get(),
            probe.rows * largest.y + (probe.rows - 1) * spacing_.get()};
  }
  const MosaicLayout l = mosaicLayout(size, static_cast<int>(images.size()), columns_.get(), spacing_.get());
  Image out(size.x, size.y, premultiply(background_.get()));
  if (!images.empty()) out.setDepthRange(images.front()->depthRange());
  for (std::size_t i = 0; i < images.size(); ++i) {
    const Image& src = *images[i];
    if (src.empty() || l.cell.x <= 0 || l.cell.y <= 0) continue;
    const glm::ivec2 o = l.origin(static_cast<int>(i));
    if (src.size() == l.cell) {
      for (int y = 0; y < l.cell.y; ++y)
        for (int x = 0; x < l.cell.x; ++x) {
          if (o.x + x >= size.x || o.y + y >= size.y) continue;
          out.color(o.x + x, o.y + y) = src.color(x, y);
          out.depth(o.x + x, o.y + y) = src.depth(x, y);
        }
      continue;
    }
    // Scale to fit, keeping the aspect, centred (nearest neighbour).
    const float s = std::min(static_cast<float>(l.cell.x) / src.width(), static_cast<float>(l.cell.y) / src.height());
    const glm::ivec2 fitted = glm::max(glm::ivec2(glm::vec2(src.size()) * s), glm::ivec2(1));
    const glm::ivec2 pad = (l.cell - fitted) / 2;
    for (int y = 0; y < fitted.y; ++y)
      for (int x = 0; x < fitted.x; ++x) {
        const int sx = std::min(src.width() - 1, static_cast<int>((x + 0.5f) / s));
        const int sy = std::min(src.height() - 1, static_cast<int>((y + 0.5f) / s));
        const int dx = o.x + pad.x + x, dy = o.y + pad.y + y;
        if (dx >= size.x || dy >= size.y) continue;
        out.color(dx, dy) = src.color(sx, sy);
        out.depth(dx, dy) = src.depth(sx, sy);
      }
  }
  out_.setData(std::make_shared<const Image>(std::move(out)));
}

void ImageMosaic::forwardEvent(Event& event) {
  auto* mouse = dynamic_cast<MouseEvent*>(&event);
  if (!mouse) {
    Processor::forwardEvent(event);
    return;
  }
  const MosaicLayout l = layout(mouse->viewSize());
  std::optional<int> target = l.cellAt(mouse->position());
  const bool dragging = captured_ && (mouse->action() == MouseEvent::Action::Move ||
                                      mouse->action() == MouseEvent::Action::Release);
  if (dragging) target = captured_;
  if (mouse->action() == MouseEvent::Action::Press) captured_ = target;
  if (mouse->action() == MouseEvent::Action::Release) captured_.reset();
  if (!target || *target >= static_cast<int>(in_.connections().size())) return;

  const glm::vec2 position = mouse->position();
  const glm::ivec2 viewSize = mouse->viewSize();
  mouse->setView(position - glm::vec2(l.origin(*target)), l.cell);
  in_.connections()[static_cast<std::size_t>(*target)]->owner()->propagateEvent(*mouse);
  mouse->setView(position, viewSize);
}

}  // namespace voxflow
