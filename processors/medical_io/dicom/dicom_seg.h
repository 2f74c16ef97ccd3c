#pragma once
// DICOM Segmentation (SEG, SOP class 1.2.840.10008.5.1.4.1.1.66.4) read as
// a label map: one value per voxel, the segment's Segment Number, with a
// LabelTable of the segments (name: Segment Label; colour: Recommended
// Display CIELab Value as sRGB, dicom_cielab.h; terminology: the Segmented
// Property Type Code Sequence's first item as "code value^scheme^meaning").
//
// Read through GDCM, not DCMTK's dcmseg: GDCM has no SEG object model, but
// a SEG is a multi-frame image whose attributes this reader takes one by
// one as the enhanced-image reader does (dicom_elements.h), and GDCM is the
// one DICOM parser Voxflow guards: every file is walked by the pre-scan
// (dicom_prescan.h) before GDCM reads it, a hardening DCMTK's parser would
// bypass, and dcmseg would bring a second toolkit of a dozen libraries into
// the process for what is a few sequences and a bit array.
//
//  - Binary segmentations (Bits Allocated 1): the frames' bits are one run,
//    frame after frame with no padding between them, the lowest bit of each
//    byte first (PS3.5 8.1.1); native pixel data only.
//  - Fractional ones (Bits Allocated 8, probability or occupancy): a pixel
//    is in its frame's segment where its value is at least half of Maximum
//    Fractional Value (0.5 as a fraction); native or compressed (GDCM).
//  - Frames are placed by their own Plane Position (Image Position
//    (Patient)) and the orientation (shared, or each frame's own, which must
//    be the same): sorted along the slice normal onto one grid, its spacing
//    Spacing Between Slices where the Pixel Measures give it, else the
//    smallest distance between the frames' positions; slices no frame
//    covers are 0 (background). A frame off that grid (between its slices,
//    or shifted in its plane) is refused naming it.
//  - Overlapping segments (two segments set at one voxel; for fractional
//    ones, both non-zero there, whatever the threshold) are grouped into
//    layers by segment_layers.h's first fit, in Segment Number order: a
//    layer is a set of segments none of which overlap each other. A SEG of
//    one layer reads as one label map of all its segments (Label::layer 0).
//    One of several layers reads as a label map of that many layers, one
//    per channel, each segment in its layer (Label::layer), so every
//    segment is kept and drawn; at most Volume::kMaxChannels layers, more
//    are refused listing them ("layer 0: 1 Liver, 3 Tumour; layer 1: 2
//    Spleen"). One layer alone can be chosen: VolumeReadOptions::series N
//    (`voxflow info --series N`, VolumeSource 'dicom_series') reads layer
//    N's segments as a label map of one layer. The series option chooses
//    the layer where the SEG is the only series read (the file named, or a
//    folder of it alone); in a folder of several series it chooses the
//    series, and a multi-layer SEG there is read with all its layers.
//  - Refused too: a frame without a position or a segment, a segment number
//    the Segment Sequence does not list or lists twice, encapsulated or big
//    endian 1-bit data, pixel data shorter than the frames need (before
//    anything is allocated for them), and a grid of more than 16 slices per
//    frame (at least 2048 are allowed): two frames far apart with a tiny
//    Spacing Between Slices would otherwise claim gigabytes of background.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "medical_io/dicom/dicom_geometry.h"
#include "voxflow/data/label_table.h"
#include "voxflow/io/volume_reader.h"

namespace voxflow {

inline constexpr const char* kSegmentationStorageUid = "1.2.840.10008.5.1.4.1.1.66.4";

struct DicomSegment {
  unsigned number = 0;
  std::string label;
  std::optional<glm::uvec3> cielab;  // DICOM-scaled, where the file recommends a colour
  std::string terminology;           // "scheme^code value^meaning" (as Slicer writes it), or empty
};

// One frame's place: its position and orientation (DicomSlice's fields).
struct DicomSegFrame {
  DicomSlice slice;      // name: "frame N"
  unsigned segment = 0;  // Referenced Segment Number
};

struct DicomSegGrid {
  glm::ivec3 dimensions{0};
  glm::dvec3 spacing{1.0};
  glm::dmat4 modelToWorld{1.0};
  std::vector<int> sliceOfFrame;  // the grid's slice (z) of each frame
};

// The grid the frames lie on (see above). Throws std::runtime_error prefixed
// by `where`. `spacingBetweenSlices` and `sliceThickness` are 0 where absent.
DicomSegGrid segmentationGrid(const std::vector<DicomSegFrame>& frames, const std::string& where,
                              double spacingBetweenSlices, double sliceThickness);

struct DicomSegmentation {
  std::filesystem::path file;
  int columns = 0, rows = 0;
  std::size_t frames = 0;
  bool fractional = false;
  std::string fractionalType;  // PROBABILITY or OCCUPANCY, for fractional ones
  unsigned maxFractional = 1;  // Maximum Fractional Value (fractional)
  std::vector<DicomSegment> segments;
  std::vector<DicomSegFrame> frameInfo;
  DicomSegGrid grid;
};

// The SEG file's header (up to its pixel data). Throws naming the file.
DicomSegmentation scanDicomSegmentation(const std::filesystem::path& file);

// The segments grouped into layers. The frames' pixels are read for it
// where frames of two segments share a slice, and always `withValues`.
struct DicomSegLayers {
  std::vector<Label> labels;               // by Segment Number, each with its layer
  std::map<unsigned, std::size_t> ordinal;  // Segment Number -> index in `labels`
  int count = 1;                            // of layers
  std::string overlap;                      // the first overlap found, for messages; empty for none
  std::vector<unsigned char> values;        // the frames' pixels (0/1, or fractional values), where read
};
DicomSegLayers dicomSegmentationLayers(const DicomSegmentation& seg, const VolumeReadOptions& options,
                                       bool withValues);

// `layerChoice`: the layer the caller's series option names ("" for none),
// or nullopt where that option chose a series instead (see above).

// The keys `voxflow info` shows: dimensions, geometry, segments [{number,
// label, color, terminology, layer}], layers (their count) and layer
// ("single" or "layer N"). Reads the pixels where segments may overlap (see
// dicomSegmentationLayers); refuses a multi-layer SEG without a chosen layer
// as the read does.
nlohmann::json describeDicomSegmentation(const DicomSegmentation& seg, const std::optional<std::string>& layerChoice,
                                         const VolumeReadOptions& options);

VolumeSequence readDicomSegmentation(const DicomSegmentation& seg, const VolumeReadOptions& options,
                                     const std::optional<std::string>& layerChoice);

}  // namespace voxflow
