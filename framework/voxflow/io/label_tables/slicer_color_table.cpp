// 3D Slicer's colour tables: the .ctbl text format and the .csv form
// (label_table_file.h).
#include <map>
#include <stdexcept>

#include "voxflow/io/label_tables/label_table_lines.h"

namespace voxflow::label_tables {
namespace {

constexpr std::int64_t kLargestValue = 4294967295;

glm::vec4 colour255(const LineParser& at, const std::string& r, const std::string& g, const std::string& b,
                    const std::string& a) {
  return {static_cast<float>(at.integer(r, 0, 255, "red")) / 255.0f,
          static_cast<float>(at.integer(g, 0, 255, "green")) / 255.0f,
          static_cast<float>(at.integer(b, 0, 255, "blue")) / 255.0f,
          static_cast<float>(at.integer(a, 0, 255, "alpha")) / 255.0f};
}

// The fields of one CSV record; "..." may hold commas and "" is a quote.
std::vector<std::string> csvFields(const LineParser& at, const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back().push_back('"');
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back().push_back(c);
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back().push_back(c);
    }
  }
  if (quoted) at.fail("a quoted field has no closing '\"'");
  for (auto& f : out) {
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t')) f.pop_back();
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.erase(f.begin());
  }
  return out;
}

}  // namespace

LabelTable parseSlicerColorTable(const std::filesystem::path& path, const std::string& text) {
  LabelCollector labels(path);
  for (const TextLine& line : linesOf(text)) {
    if (isCommentOrBlank(line.text)) continue;
    const LineParser at(path, line);
    const auto w = at.words();
    if (w.size() < 6) at.fail("has " + std::to_string(w.size()) + " columns; a colour table line is 'value name r g b a'");
    Label l;
    l.value = static_cast<std::uint32_t>(at.integer(w[0], 0, kLargestValue, "the value"));
    l.name = w[1];
    l.color = colour255(at, w[2], w[3], w[4], w[5]);
    labels.add(at, line.number, std::move(l));
  }
  return labels.table();
}

LabelTable parseSlicerCsv(const std::filesystem::path& path, const std::string& text) {
  const auto lines = linesOf(text);
  std::size_t i = 0;
  while (i < lines.size() && isCommentOrBlank(lines[i].text)) ++i;
  if (i == lines.size()) throw std::runtime_error(path.string() + ": is empty (no header row)");
  const LineParser headerAt(path, lines[i]);
  std::map<std::string, std::size_t> column;
  const auto header = csvFields(headerAt, lines[i].text);
  for (std::size_t c = 0; c < header.size(); ++c) column[header[c]] = c;
  for (const char* needed : {"LabelValue", "Name", "Color_R", "Color_G", "Color_B", "Color_A"})
    if (!column.contains(needed))
      headerAt.fail(std::string("the header row has no '") + needed +
                    "' column (a Slicer colour CSV has LabelValue,Name,Color_R,Color_G,Color_B,Color_A)");
  LabelCollector labels(path);
  for (++i; i < lines.size(); ++i) {
    if (isCommentOrBlank(lines[i].text)) continue;
    const LineParser at(path, lines[i]);
    const auto f = csvFields(at, lines[i].text);
    if (f.size() < header.size())
      at.fail("has " + std::to_string(f.size()) + " fields; the header row has " + std::to_string(header.size()));
    const auto get = [&](const char* name) { return f[column.at(name)]; };
    Label l;
    l.value = static_cast<std::uint32_t>(at.integer(get("LabelValue"), 0, kLargestValue, "LabelValue"));
    l.name = get("Name");
    l.color = colour255(at, get("Color_R"), get("Color_G"), get("Color_B"), get("Color_A"));
    labels.add(at, lines[i].number, std::move(l));
  }
  return labels.table();
}

}  // namespace voxflow::label_tables
