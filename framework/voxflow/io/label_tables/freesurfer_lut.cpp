// FreeSurfer's colour lookup tables (FreeSurferColorLUT.txt and the
// tables of annotations; label_table_file.h): "value name r g b t", t the
// transparency, so the opacity is (255 - t) / 255; an optional seventh
// number is a tissue type.
#include "voxflow/io/label_tables/label_table_lines.h"

namespace voxflow::label_tables {

LabelTable parseFreeSurferLut(const std::filesystem::path& path, const std::string& text) {
  LabelCollector labels(path);
  for (const TextLine& line : linesOf(text)) {
    if (isCommentOrBlank(line.text)) continue;
    const LineParser at(path, line);
    const auto w = at.words();
    if (w.size() != 6 && w.size() != 7)
      at.fail("has " + std::to_string(w.size()) + " columns; a FreeSurfer LUT line is 'value name r g b t'");
    Label l;
    l.value = static_cast<std::uint32_t>(at.integer(w[0], 0, 4294967295, "the value"));
    l.name = w[1];
    const auto transparency = at.integer(w[5], 0, 255, "the transparency");
    l.color = {static_cast<float>(at.integer(w[2], 0, 255, "red")) / 255.0f,
               static_cast<float>(at.integer(w[3], 0, 255, "green")) / 255.0f,
               static_cast<float>(at.integer(w[4], 0, 255, "blue")) / 255.0f,
               static_cast<float>(255 - transparency) / 255.0f};
    if (w.size() == 7) at.integer(w[6], 0, 1000000, "the tissue type");
    labels.add(at, line.number, std::move(l));
  }
  return labels.table();
}

}  // namespace voxflow::label_tables
