#pragma once
// Opening a volume file or folder by name, through a VolumeReaderRegistry
// (volume_reader_registry.h: the application's, which its modules filled).
// This backs the VolumeSource processor and the CLI's `voxflow info`.
// Every failure is a std::runtime_error that names the file.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "voxflow/data/volume_sequence.h"
#include "voxflow/io/volume_reader.h"
#include "voxflow/io/volume_reader_registry.h"

namespace voxflow {

VolumeSequence loadVolumeFile(const VolumeReaderRegistry& readers, const std::filesystem::path& path,
                              const VolumeReadOptions& options = {});

// Describes the file:
//   {"file": "...", "format": "nifti-1" | "raw" | "dicom" | ..., "compressed": bool,
//    "dimensions": [x, y, z], "timesteps": n, "spacing": [mm, mm, mm],
//    "voxel_type": "int16", "stored_type": "int16", "min": v, "max": v,
//    "times": [s, ...], "world_extent": [mm, mm, mm],
//    "model_to_world": [[4 numbers] x 4 rows]}, plus each format's own keys
//    (DICOM: "series": [{"index", "uid", "description", "modality", "size"}]).
// "stored_type" is the file's own type (differs from voxel_type when the
// reader converts, e.g. float64 -> float32); min/max are over all steps, as
// integers for integer voxel types. Without `withRange` only headers are
// read and min/max are left out. model_to_world is the file's placement
// (LPS patient mm), or Volume's default (centred at the origin).
nlohmann::json describeVolumeFile(const VolumeReaderRegistry& readers, const std::filesystem::path& path,
                                  const VolumeReadOptions& options = {}, bool withRange = true);

}  // namespace voxflow
