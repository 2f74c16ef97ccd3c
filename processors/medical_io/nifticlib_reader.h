#pragma once
// NIfTI-2 files and NIfTI-1 .hdr/.img pairs, through nifticlib (nifti2_io):
// the formats the hand-written NIfTI-1 single-file reader (nifti_reader.h)
// leaves out. The same rules as there: every common datatype (converted as
// nifti_reader.h says), scl_slope/inter, sform before qform into an LPS
// model-to-world, 4D as time steps; what the header claims is checked
// against the file's size and the allocation limit before nifticlib loads
// anything, and nifticlib's own messages are silenced.
#include <filesystem>

#include "medical_io/nifti_reader.h"

namespace voxflow {

// What nifticlib reads this file as: true for NIfTI-2 (sizeof_hdr 540) and
// for .hdr/.img pairs (an .hdr or .img name, or the "ni1" magic).
bool needsNifticlib(const std::filesystem::path& path);

NiftiHeaderInfo readNiftiHeaderWithNifticlib(const std::filesystem::path& path);
VolumeSequence readNiftiWithNifticlib(const std::filesystem::path& path, const VolumeReadOptions& options = {});

}  // namespace voxflow
