#include "voxflow/io/label_tables/label_table_file.h"

#include <cctype>
#include <stdexcept>

#include "voxflow/io/label_tables/label_table_lines.h"
#include "voxflow/io/regular_file.h"

namespace voxflow {
namespace {

constexpr std::size_t kMaxLabelTableBytes = std::size_t{16} << 20;

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string_view labelTableFormatName(LabelTableFormat format) {
  switch (format) {
    case LabelTableFormat::SlicerColorTable: return "slicer-ctbl";
    case LabelTableFormat::SlicerCsv: return "slicer-csv";
    case LabelTableFormat::ItkSnap: return "itk-snap";
    case LabelTableFormat::FreeSurferLut: return "freesurfer-lut";
  }
  return "?";
}

LabelTableFormat labelTableFormatOf(const std::filesystem::path& path, const std::string& text) {
  const std::string name = lower(path.filename().string());
  if (name.ends_with(".ctbl")) return LabelTableFormat::SlicerColorTable;
  if (name.ends_with(".csv")) return LabelTableFormat::SlicerCsv;
  std::string comments;
  bool quotedName = false;
  for (const auto& line : label_tables::linesOf(text)) {
    const auto first = line.text.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    if (line.text[first] == '#') comments += lower(line.text) + "\n";
    else if (line.text.find('"') != std::string::npos) quotedName = true;
  }
  if (quotedName || comments.find("itk-snap") != std::string::npos) return LabelTableFormat::ItkSnap;
  if (name.find("lut") != std::string::npos || comments.find("freesurfer") != std::string::npos)
    return LabelTableFormat::FreeSurferLut;
  if (comments.find("color table file") != std::string::npos) return LabelTableFormat::SlicerColorTable;
  throw std::runtime_error(path.string() +
                           ": cannot tell which label table format this is: Slicer's .ctbl and FreeSurfer's LUT have "
                           "the same columns but read the fourth number the other way round (alpha, transparency); "
                           "name a Slicer table *.ctbl and a FreeSurfer one *LUT.txt");
}

LabelTable parseLabelTable(const std::filesystem::path& path, const std::string& text, LabelTableFormat format) {
  switch (format) {
    case LabelTableFormat::SlicerColorTable: return label_tables::parseSlicerColorTable(path, text);
    case LabelTableFormat::SlicerCsv: return label_tables::parseSlicerCsv(path, text);
    case LabelTableFormat::ItkSnap: return label_tables::parseItkSnapLabels(path, text);
    case LabelTableFormat::FreeSurferLut: return label_tables::parseFreeSurferLut(path, text);
  }
  throw std::logic_error("parseLabelTable: unknown format");
}

LabelTable readLabelTableFile(const std::filesystem::path& path) {
  const std::string text = readRegularFile(path, "label table", kMaxLabelTableBytes);
  return parseLabelTable(path, text, labelTableFormatOf(path, text));
}

}  // namespace voxflow
