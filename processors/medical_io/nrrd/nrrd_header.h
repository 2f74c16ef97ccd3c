#pragma once
// The header of an NRRD file (teem's "nearly raw raster data"), parsed and
// checked: what the voxels are (type, sizes, encoding, byte order), where
// they are (after the header, or in a detached data file) and where they
// lie (space, space directions, space origin, kinds, spacings). Key/value
// pairs ("key:=value") are kept for what builds on NRRD (Slicer's
// Segment<N>_* fields, slicer_segmentation.h).
//
// The header is read line by line with a bound on each line and on the
// whole header (header_lines.h): an NRRD header is text up to a blank line,
// and after it come the voxels, so a file without that blank line (or a
// hostile one) must not be held whole as one "line".
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow {

struct NrrdHeader {
  int version = 0;             // the 4 of "NRRD0004"
  std::string type;            // canonical: "int8", "uint8", "int16", "uint16", "int32", "uint32",
                               // "int64", "uint64", "float", "double"
  std::size_t typeSize = 0;
  std::vector<std::int64_t> sizes;  // one per axis, axis 0 fastest
  bool gzip = false;           // encoding gzip; else raw
  bool bigEndian = false;
  // The named space, canonical ("right-anterior-superior", ...), or empty.
  std::string space;
  int spaceDimension = 0;      // 3 with a space or `space dimension: 3`; 0 without
  // Per axis: the direction (with the spacing in its length) in the file's
  // space, or nullopt for a non-spatial axis ("none"). Empty without the field.
  std::vector<std::optional<glm::dvec3>> directions;
  std::optional<glm::dvec3> origin;
  std::vector<std::string> kinds;   // lower case; empty without the field
  std::vector<double> spacings;     // NaN where "nan"; empty without the field
  std::vector<double> axisMins;     // NaN where "nan"; empty without the field
  std::string content;
  // Where the voxels are: this file after `dataOffset` header bytes, or a
  // detached data file (resolved and checked by referenced_file.h).
  std::filesystem::path dataFile;
  bool detached = false;
  std::uint64_t dataOffset = 0;
  std::int64_t lineSkip = 0;
  std::int64_t byteSkip = 0;        // -1: the data is the file's last bytes (raw only)
  // "key:=value" pairs in file order, the value's escapes (\n, \\) undone.
  std::vector<std::pair<std::string, std::string>> keyValues;

  int dimension() const { return static_cast<int>(sizes.size()); }
  std::uint64_t voxelCount() const;  // checked when parsed: fits 2^63
  // The key's value, or nullopt.
  std::optional<std::string> keyValue(const std::string& key) const;
};

// Parses and checks the header of `path` (.nrrd with attached data, or .nhdr
// naming a data file). Throws std::runtime_error naming the file (and the
// line) for a header that is not NRRD, is malformed, or asks for what is not
// read: encodings other than raw and gzip, multi-file data, "block" data.
NrrdHeader readNrrdHeader(const std::filesystem::path& path);

// Whether `head` (the first bytes of a file) starts with the NRRD magic.
bool hasNrrdMagic(const std::string& head);

}  // namespace voxflow
