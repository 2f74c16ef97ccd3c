#pragma once
// What the values of a label map mean: value -> name, colour, visibility and
// optional terminology (a segmentation from 3D Slicer, a parcellation's
// colour table, a DICOM SEG's segments).
//
// A Volume that carries a LabelTable (Volume::labels()) is a label map: its
// values are categories, never intensities, so nothing interpolates between
// them (textures sample the nearest voxel, resampling picks the nearest
// value) and renderers colour them from the table rather than through a
// transfer function.
//
// A label map may have several layers (Volume channels), for segments that
// overlap: Slicer's layers, a DICOM SEG's overlapping segments. A label is
// then known by its layer and its value, and one value may name different
// labels in different layers (Slicer numbers each layer's segments from 1).
// (layer, value) pairs are unique and kept sorted, layer first; value 0 is
// background in every layer by convention and is only in the table when
// the file names it. Colours are linear RGBA in
// [0,1] (the files' 0..255 sRGB triplets divided by 255: the same numbers
// Slicer and ITK-SNAP show).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow {

struct Label {
  std::uint32_t value = 0;
  std::string name;
  glm::vec4 color{1.0f};
  bool visible = true;
  // Coded terminology where the file gives one, "scheme^code^meaning" (Slicer's
  // "SCT^12738006^Brain" style, a DICOM SEG's property type); empty if none.
  std::string terminology;
  // Which layer (channel) of a multi-layer label map holds this label; 0 in
  // a map of one layer (also one merged from a file's layers).
  int layer = 0;

  bool operator==(const Label&) const = default;
};

class LabelTable {
 public:
  LabelTable() = default;
  // Throws std::invalid_argument for a value repeated in one layer, a colour
  // component outside [0,1] or not finite, or a negative layer.
  explicit LabelTable(std::vector<Label> labels);

  const std::vector<Label>& labels() const { return labels_; }
  bool empty() const { return labels_.empty(); }
  std::size_t size() const { return labels_.size(); }
  // The label of `value` in `layer`, or nullptr where the table does not name it.
  const Label* find(std::uint32_t value, int layer = 0) const;

  // A table naming every value in `values` (sorted or not, repeats ignored):
  // the entries of `named` where it has one, otherwise "Label N" in
  // defaultColor(N). Value 0 is left out unless `named` names it.
  static LabelTable covering(const std::vector<std::uint32_t>& values, const LabelTable& named);
  // The same for each layer: valuesOfLayer[l] are the values present in
  // layer l; a label `named` does not have is "Label N (layer l)" there.
  static LabelTable covering(const std::vector<std::vector<std::uint32_t>>& valuesOfLayer, const LabelTable& named);

  // A colour for a value the file gives none: hues spaced by the golden
  // angle, so neighbouring values (1, 2, 3, ...) differ clearly and many
  // labels stay distinguishable.
  static glm::vec4 defaultColor(std::uint32_t value);

  bool operator==(const LabelTable&) const = default;

 private:
  std::vector<Label> labels_;
};

}  // namespace voxflow
