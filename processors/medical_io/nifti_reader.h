#pragma once
// Reading NIfTI-1 and NIfTI-2 files: single files (.nii, .nii.gz) and
// .hdr/.img pairs (either name, either part gzip'd), 3D or 4D.
//
// One reader for all four, parsed by hand on zlib (gzip_reader.h) rather
// than by nifticlib: there used to be a second reader on nifticlib for
// NIfTI-2 and pairs, and every rule below (scaling, sform before qform,
// units, sizes) lived twice and drifted. nifticlib also prints to stderr and
// trusts the header's sizes; here the two header layouts become one set of
// fields, those fields pass one set of rules, and every size the header
// claims is checked against what the file holds: a lying header becomes one
// std::runtime_error that names the file, what the header says and what the
// file has ("ch2.nii.gz: header says 181x217x181 uint8 (7.1 MB of voxels from
// byte 352) but the file holds only 3.2 MB of voxels"). Nothing is printed.
// (nifticlib's quaternion maths, nifti_quatern_to_dmat44, is still used.)
//
// What is read, and how:
//  - Version and byte order: from sizeof_hdr (348: NIfTI-1, 540: NIfTI-2)
//    in either order; data swapped to the machine's order. The magic must
//    be "n+1"/"n+2" (single file) or "ni1"/"ni2" (a pair's .hdr).
//  - Datatypes: uint8, int16, uint16, float32 are kept as they are; int8
//    becomes int16 (exact); int32, uint32, int64, uint64 and float64 become
//    float32 (large integers lose precision). Complex, RGB, binary: an error.
//  - Scaling: when scl_slope is finite, non-zero and (slope != 1 or
//    inter != 0), every voxel becomes float32 `stored * slope + inter`, the
//    real-world value; otherwise stored values are kept (slope 0 means "no
//    scaling" in the standard, slope 1 / inter 0 changes nothing). A valid
//    slope with a NaN or infinite inter is an error, and so is a finite
//    stored value whose result is no finite float32 (slope 1e38).
//  - Spacing: |pixdim[1..3]| in mm (xyzt_units metres / microns converted;
//    unknown units taken as mm); 0 or non-finite spacing becomes 1.
//  - Time: dim[4] steps at times i * pixdim[4] in seconds (msec/usec
//    converted); a TR of 0 or less gives times 0, 1, 2, ... dim[5..7] must be 1.
//    A TR of 100 or more in "seconds" (or no unit) is read as milliseconds:
//    old FSL wrote milliseconds under the seconds code (example4d.nii.gz).
//  - vox_offset below the header's size in a single file (some old writers
//    leave it 0) is taken as right after it (352, 544); in a pair it is the
//    offset into the .img. Negative or above 1e12: an error.
//  - Orientation: the sform when sform_code > 0 (the standard prefers it),
//    else the qform when qform_code > 0 (quaternion maths by nifticlib's
//    nifti_quatern_to_dmat44), becomes each step's modelToWorld, converted
//    from NIfTI's RAS to Voxflow's LPS patient coordinates (x and y negated).
//    A matrix that is not finite or places nothing (determinant 0, e.g. an
//    all-zero sform) is passed over for the next. With neither, the volume
//    keeps Volume's default placement.
//  - Label maps: intent_code 1002 (NIFTI_INTENT_LABEL) makes every step a
//    label map (voxflow/data/label_table.h). Values that the rules above
//    make float32 (int32, uint32, int64, float, scaled) become uint16 or
//    int16 when every value is a whole number that fits, else uint32 for
//    whole numbers 0..2^24 - 1 (float32 holds every integer below 2^24
//    exactly, and no other integer rounds onto one), else an error: a label's value is its name and must not be
//    rounded. Names and colours
//    come from the colour table that aux_file names when that file lies
//    beside the header (label_tables/label_table_file.h: Slicer .ctbl or
//    .csv, ITK-SNAP, FreeSurfer LUT); values it does not name, or all
//    without one, are "Label N" in a default colour. describe() reads the
//    voxels of such a wide label map to say its voxel type.
//  - Memory: what the header claims is checked against the allocation limit
//    (size_limits.h) before anything is allocated; types that are converted
//    are converted chunk by chunk, never held in both types at once; a
//    .nii.gz's buffer grows only as its data arrives.
//  - Not supported, each a clear error: Analyze 7.5 (no magic), 5D and up.
#include <cstdint>
#include <filesystem>
#include <string>

#include <glm/glm.hpp>

#include "voxflow/data/volume_sequence.h"
#include "voxflow/data/voxel_type.h"
#include "voxflow/io/volume_reader.h"

namespace voxflow {

// What the header of a NIfTI file says, after validation.
struct NiftiHeaderInfo {
  glm::ivec3 dimensions{0};
  int timesteps = 1;
  glm::vec3 spacing{1.0f};      // mm
  double timeStep = 1.0;        // seconds between steps (1 when the header has none)
  bool timeStepAssumedMilliseconds = false;  // the ">= 100 s" rule above applied
  std::string storedType;       // the file's datatype: "uint8", "int16", "float64", ...
  VoxelType voxelType{};        // what readNifti() returns
  bool scaled = false;          // scl_slope/scl_inter applied (voxelType is float32)
  double sclSlope = 0.0, sclInter = 0.0;
  bool bigEndian = false;
  bool compressed = false;      // gzip
  std::uint64_t dataOffset = 0; // vox_offset as used
  std::string description;      // descrip, trimmed
  bool labelMap = false;        // intent_code 1002 (NIFTI_INTENT_LABEL)
  std::string auxFile;          // aux_file, trimmed
  std::string orientation = "none";  // where indexToLps comes from: "sform", "qform" or "none"
  glm::dmat4 indexToLps{1.0};        // voxel index (i, j, k) -> LPS mm
};

// Reads and checks the header only (cheap: no voxel data is read, though the
// size check of a .nii.gz has to wait for readNifti()).
NiftiHeaderInfo readNiftiHeader(const std::filesystem::path& path);

// Reads the whole file. A 3D file gives a one-step sequence at time 0.
VolumeSequence readNifti(const std::filesystem::path& path, const VolumeReadOptions& options = {});

// The reader of volume_reader.h for .nii and .nii.gz.
class NiftiReader final : public VolumeReader {
 public:
  const VolumeReaderInfo& info() const override;
  bool recognizes(std::span<const unsigned char> head) const override;
  nlohmann::json describe(const std::filesystem::path& path, const VolumeReadOptions& options) const override;
  VolumeSequence read(const std::filesystem::path& path, const VolumeReadOptions& options) const override;
};

}  // namespace voxflow
