#pragma once
// One multi-frame DICOM file (Number of Frames > 1) through GDCM.
//
//  - Enhanced CT/MR and any file with a Per-frame Functional Groups
//    Sequence (5200,9230): each frame's Image Position/Orientation from the
//    Plane Position/Orientation Sequences, its Pixel Spacing and Slice
//    Thickness from the Pixel Measures Sequence, its Rescale Slope/Intercept
//    from the Pixel Value Transformation Sequence (the frame's own, else the
//    Shared Functional Groups', else the top level's). The Frame Content
//    Sequence's Temporal Position Index, or the Dimension Index Value of a
//    temporal dimension (Dimension Index Sequence (0020,9222) pointing at a
//    temporal attribute), and the Cardiac Synchronization Sequence's Nominal
//    Cardiac Trigger Delay Time or the Temporal Position Sequence's time
//    offset make a time series: dicom_frames.h says how.
//  - An RT Dose file with a Grid Frame Offset Vector (3004,000C) is one 3D
//    grid: frame i lies that offset along the slice normal from the Image
//    Position (relative to the first offset), stacked and checked as slices.
//  - Another classic multi-frame file (cine: ultrasound, XA, MR cine; one
//    position for all frames) is a 2D+t series, each frame one step of depth
//    1; step times from Frame Time Vector (0018,1065) or Frame Time (0018,1063).
//  - The header is read up to the pixel data (describe reads no pixels);
//    native (uncompressed, little or big endian) pixels read frame by frame
//    straight from the file where the pre-scan found them (dicom_native.h;
//    peak memory: the volumes and one frame), compressed ones decoded by
//    GDCM alone (dicom_decode.h); converted frame by frame with a progress
//    report per frame.
//  - Colour frames (dicom_colour.h: RGB, YBR_FULL, YBR_FULL_422; an
//    ultrasound cine, a multi-frame secondary capture) become volumes of 3
//    channels, r, g, b interleaved.
//  - Refused: a per-frame sequence whose item count is not the Number of
//    Frames, and the colour dicom_colour.h refuses.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "medical_io/dicom/dicom_colour.h"
#include "medical_io/dicom/dicom_frames.h"
#include "medical_io/dicom/dicom_pixels.h"
#include "voxflow/io/volume_reader.h"

namespace voxflow {

struct DicomMultiFrame {
  std::filesystem::path file;
  bool enhanced = false;  // frames described by functional groups; else classic (cine)
  std::size_t frames = 0;
  int columns = 0, rows = 0;
  DicomPixelFormat format;
  std::optional<DicomColour> colour;   // colour frames: 3 channels
  std::vector<DicomRescale> rescales;  // one per frame
  VoxelType output = VoxelType::Float32;
  DicomFrameLayout layout;
};

// The file's header (up to its pixel data). Throws naming the file.
DicomMultiFrame scanMultiFrame(const std::filesystem::path& file);

// The keys `voxflow info` shows: frames, timesteps, times, geometry of the
// first step.
nlohmann::json describeMultiFrame(const DicomMultiFrame& header);

VolumeSequence readMultiFrame(const DicomMultiFrame& header, const VolumeReadOptions& options);

}  // namespace voxflow
