#pragma once
// Label tables in the files other tools write, read into a LabelTable
// (voxflow/data/label_table.h): value -> name, colour, visibility.
//
//  - 3D Slicer colour table (.ctbl): "value name r g b a", 0..255 each,
//    a = 255 opaque. Columns after the sixth are ignored.
//  - 3D Slicer colour table as CSV (.csv): a header row naming LabelValue,
//    Name, Color_R, Color_G, Color_B, Color_A (0..255) in any order among
//    other columns; quoted fields may hold commas.
//  - ITK-SNAP label description: IDX R G B A VIS MSH "LABEL", A in 0..1,
//    VIS 0 or 1 (hidden or shown).
//  - FreeSurfer colour LUT (FreeSurferColorLUT.txt): "value name r g b t"
//    where the fourth number is transparency, so the opacity is 255 - t
//    (FreeSurfer's own reader, CTABreadASCII, does the same): 0 is opaque.
//    A seventh number (tissue type) is ignored.
//
// Which format a file is: .ctbl and .csv by name; any other name (.txt,
// .lut, .label) by its content: quoted names make ITK-SNAP, a name with
// "lut" in it or comments naming FreeSurfer make FreeSurfer, comments
// naming a Slicer "Color table file" make Slicer. A six-column file that
// says none of that is refused: Slicer's and FreeSurfer's columns look the
// same and read their fourth number the other way round.
//
// Files are read whole up to 16 MB (regular_file.h). Every error is a
// std::runtime_error "<file>:<line>: <what>"; a value named twice is one.
#include <filesystem>
#include <string>
#include <string_view>

#include "voxflow/data/label_table.h"

namespace voxflow {

enum class LabelTableFormat { SlicerColorTable, SlicerCsv, ItkSnap, FreeSurferLut };

// "slicer-ctbl", "slicer-csv", "itk-snap", "freesurfer-lut".
std::string_view labelTableFormatName(LabelTableFormat format);

// The format of `path` holding `text`, as above. Throws when it cannot be told.
LabelTableFormat labelTableFormatOf(const std::filesystem::path& path, const std::string& text);

// Reads and parses `path`.
LabelTable readLabelTableFile(const std::filesystem::path& path);

// Parses `text` (the contents of `path`, named in errors) as `format`.
LabelTable parseLabelTable(const std::filesystem::path& path, const std::string& text, LabelTableFormat format);

}  // namespace voxflow
