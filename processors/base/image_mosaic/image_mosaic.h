#pragma once
// ImageMosaic: lays out any number of images in a grid, in the order they
// were connected, left to right and top to bottom (paper §5.1: all slices
// of a volume "arranged for instance in a checker-board pattern physicians
// are familiar with").
//
// Every cell has the same size: (output - (columns-1) * spacing) / columns
// wide, likewise high for the rows; the mosaic asks each input for exactly
// that size (Processor::updateRequestedSizes), so a renderer upstream draws
// at the cell's resolution. An input of another size is scaled (nearest)
// to fit its cell, keeping its aspect, centred.
//
// Mouse events over a cell go to that cell's input only, in the cell's own
// coordinates and size (MouseEvent::setView); a drag that starts in a cell
// stays with it until the button is released; events over the spacing are
// dropped. Other events go to every input.
//
// Inport:  images (Image, multi)
// Outport: image (Image)  the requested size, or the grid of the inputs'
//          largest size when nobody asks
// Properties:
//   columns     int 0..64, 0 (default) = ceil(sqrt(count))
//   spacing     int 0..64 px between cells (default 2)
//   background  straight RGBA of the spacing and empty cells (default transparent)
#include <optional>

#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

struct MosaicLayout {
  int count = 0;
  int columns = 1;
  int rows = 1;
  int spacing = 0;
  glm::ivec2 cell{0, 0};
  glm::ivec2 origin(int index) const {
    return {(index % columns) * (cell.x + spacing), (index / columns) * (cell.y + spacing)};
  }
  // The cell under a position of the output, or nullopt (spacing, empty cell, outside).
  std::optional<int> cellAt(glm::vec2 position) const;
};

MosaicLayout mosaicLayout(glm::ivec2 outputSize, int count, int columns, int spacing);

class ImageMosaic : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  ImageMosaic();

  void updateRequestedSizes() override;
  // The layout the mosaic uses for an output of `size` with its current inputs.
  MosaicLayout layout(glm::ivec2 size) const;

 protected:
  void process(EvaluationContext& ctx) override;
  void forwardEvent(Event& event) override;

 private:
  ImageInport in_{"images", "The images, in connection order", false, Inport::Kind::Multi};
  ImageOutport out_{"image", "The mosaic"};
  IntProperty columns_{"columns", "Columns (0: automatic)", 0, 0, 64};
  IntProperty spacing_{"spacing", "Spacing (px)", 2, 0, 64};
  ColorProperty background_{"background", "Background", glm::vec4(0.0f)};
  std::optional<int> captured_;  // the cell a drag started in
};

}  // namespace voxflow
