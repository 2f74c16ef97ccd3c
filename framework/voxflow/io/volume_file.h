#pragma once
// Opening a volume file by name: the format follows from the extension.
// This backs the VolumeSource processor and the CLI's `voxflow info FILE`.
//
//   .nii, .nii.gz   NIfTI-1 (see nifti_reader.h), 3D or 4D
//   .json           a voxflow-raw description of a raw file (raw_description_json.h)
//   .raw, .dat      a raw file with its description next to it as FILE.json
//                   (data-cache/ct-head/matrix.dat + matrix.dat.json)
//
// Extensions are matched case-insensitively. Every failure is a
// std::runtime_error that names the file.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "voxflow/data/volume_sequence.h"

namespace voxflow {

VolumeSequence loadVolumeFile(const std::filesystem::path& path);

// Loads the file and describes it:
//   {"file": "...", "format": "nifti-1" | "raw", "compressed": bool,
//    "dimensions": [x, y, z], "timesteps": n, "spacing": [mm, mm, mm],
//    "voxel_type": "int16", "stored_type": "int16", "min": v, "max": v,
//    "times": [s, ...], "world_extent": [mm, mm, mm]}
// "stored_type" is the file's own type (differs from voxel_type when the
// reader converts, e.g. float64 -> float32); min/max are over all steps, as
// integers for integer voxel types.
nlohmann::json describeVolumeFile(const std::filesystem::path& path);

// The supported extensions for messages and file dialogs: ".nii, .nii.gz, ...".
std::string supportedVolumeFileExtensions();

}  // namespace voxflow
