#pragma once
// How the frames of one multi-frame DICOM file become volumes: from each
// frame's geometry and temporal attributes alone (no GDCM here, so the rules
// are tested on frames with known positions).
//
//  - Frames with per-frame positions (enhanced CT/MR, any file with a
//    Per-frame Functional Groups Sequence) are grouped into time steps:
//    by their temporal index when every frame has one (Temporal Position
//    Index, or the Dimension Index Value of a temporal dimension); else by
//    their time (cardiac trigger delay, temporal offset) when every frame has
//    one and some frames share a position. Without either, all frames are
//    one volume. Each step is then one stack, sorted along the slice normal
//    by dicom_geometry.h (spacing from the positions; mixed orientations,
//    uneven spacing and two frames at one place refused naming the frames),
//    and every step must hold as many frames as the first.
//  - A classic multi-frame file (cine: one position for all frames) is a
//    2D+t series: every frame a volume one slice deep.
//  - Step times are in seconds: the frames' own times where every frame has
//    one and they increase from step to step, else steps of 1 s (as the
//    NIfTI reader does without a TR), which `timesKnown` says.
#include <optional>
#include <string>
#include <vector>

#include "medical_io/dicom/dicom_geometry.h"

namespace voxflow {

struct DicomFrame {
  DicomSlice slice;                     // name: "frame N", N from 1 as DICOM counts
  std::optional<double> temporalIndex;  // frames with one index are one time step
  std::optional<double> time;           // seconds, where the file says
};

struct DicomFrameStep {
  std::vector<std::size_t> frames;  // indices into the file's frames, in the volume's slice order
  DicomGeometry geometry;
  double time = 0.0;  // seconds
};

struct DicomFrameLayout {
  std::vector<DicomFrameStep> steps;
  bool timesKnown = false;
  std::string timeSource;  // what the times come from ("none: 1 s steps" when unknown)
};

// Frames with their own positions. Throws std::runtime_error prefixed by
// `where`. `sliceThickness` is the spacing of a one-frame step.
DicomFrameLayout volumesFromFrames(const std::vector<DicomFrame>& frames, const std::string& where,
                                   double sliceThickness, const std::string& timeSource);

// A classic multi-frame file: `frames` frames of one `image`, each a step.
// `times` (seconds) has one entry per frame, or is empty when the file gives
// none.
DicomFrameLayout cineFromFrames(const DicomSlice& image, std::size_t frames, const std::vector<double>& times,
                                const std::string& where, double sliceThickness, const std::string& timeSource);

}  // namespace voxflow
