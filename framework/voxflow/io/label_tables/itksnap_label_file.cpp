// ITK-SNAP's label description files (label_table_file.h):
//   IDX  R  G  B  A  VIS  MSH  "LABEL"
// with R, G, B in 0..255, A (opacity) in 0..1 and VIS, MSH 0 or 1.
#include "voxflow/io/label_tables/label_table_lines.h"

namespace voxflow::label_tables {

LabelTable parseItkSnapLabels(const std::filesystem::path& path, const std::string& text) {
  LabelCollector labels(path);
  for (const TextLine& line : linesOf(text)) {
    if (isCommentOrBlank(line.text)) continue;
    const LineParser at(path, line);
    const auto w = at.words();
    if (w.size() != 8)
      at.fail("has " + std::to_string(w.size()) + " columns; an ITK-SNAP label line is 'IDX R G B A VIS MSH \"LABEL\"'");
    Label l;
    l.value = static_cast<std::uint32_t>(at.integer(w[0], 0, 4294967295, "IDX"));
    l.color = {static_cast<float>(at.integer(w[1], 0, 255, "R")) / 255.0f,
               static_cast<float>(at.integer(w[2], 0, 255, "G")) / 255.0f,
               static_cast<float>(at.integer(w[3], 0, 255, "B")) / 255.0f,
               static_cast<float>(at.number(w[4], 0.0, 1.0, "A (opacity)"))};
    l.visible = at.integer(w[5], 0, 1, "VIS") == 1;
    at.integer(w[6], 0, 1, "MSH");  // mesh visibility: checked, no use here
    l.name = w[7];
    labels.add(at, line.number, std::move(l));
  }
  return labels.table();
}

}  // namespace voxflow::label_tables
