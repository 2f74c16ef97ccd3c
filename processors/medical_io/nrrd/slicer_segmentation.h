#pragma once
// 3D Slicer's segmentation files (.seg.nrrd): an NRRD label map whose
// header names the segments in key/value pairs, Segment<N>_ID, _Name,
// _Color ("r g b" in 0..1), _LabelValue, _Layer, _Extent ("i0 i1 j0 j1 k0
// k1", voxels) and _Tags ("key:value|..." with the TerminologyEntry).
//
// Segments that overlap are stored as layers: a 4D NRRD whose first axis
// (size L, fastest) holds L label maps of the same grid, each segment in the
// one its _Layer names. Files from before Slicer 4.11 have no _LabelValue
// and no _Layer: each segment is then a layer of its own holding 1 where it
// is (Slicer's own reading of such files).
//
// A multi-layer file is read as:
//  - one merged label map when the layers do not overlap (no voxel is set
//    in two layers) and no label value is used in two layers: every segment
//    keeps its value, all in layer 0;
//  - otherwise a label map of its layers, one per channel, every segment in
//    the layer its _Layer names (segment_layers.h, shared with the DICOM SEG
//    reader), so overlapping segments are drawn at once;
//  - or the one layer chosen by VolumeReadOptions.series ("0", "1", ...;
//    `voxflow info --series`), with the segments of that layer.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "medical_io/nrrd/nrrd_header.h"
#include "voxflow/data/label_table.h"

namespace voxflow {

struct SlicerSegment {
  int index = 0;  // the N of Segment<N>_
  std::string id;
  Label label;    // value, name, colour, terminology (the type code of the TerminologyEntry), layer
  std::vector<int> extent;  // 6 numbers, or empty when the file gives none
  std::string tags;         // the _Tags text as written
};

// The segments named by `h`'s key/value pairs (empty when it has none: a
// plain NRRD), sorted by N. `layers` is the number of layers the voxels hold
// (the first axis of a 4D file, else 1). Throws std::runtime_error naming
// `path` for a field that cannot be read, a layer beyond `layers`, a label
// value of 0 or two segments with one value in one layer.
std::vector<SlicerSegment> readSlicerSegments(const std::filesystem::path& path, const NrrdHeader& h, int layers);

// The segments for `voxflow info`.
nlohmann::json segmentsJson(const std::vector<SlicerSegment>& segments);

// The "code^meaning" type of a TerminologyEntry tag value
// ("...~SCT^123037004^Anatomical Structure~SCT^10200004^Liver~..." ->
// "SCT^10200004^Liver"); empty when the tag holds none.
std::string terminologyTypeOf(const std::string& tags);

}  // namespace voxflow
