#pragma once
// The module's tests read files the way the application does, through a
// registry of the module's readers (medical_readers.h), under the names the
// tests were written with.
#include "medical_io/medical_readers.h"
#include "voxflow/io/volume_file.h"

namespace voxflow {

inline VolumeSequence loadVolumeFile(const std::filesystem::path& path, const VolumeReadOptions& options = {}) {
  return loadVolumeFile(medicalVolumeReaders(), path, options);
}
inline nlohmann::json describeVolumeFile(const std::filesystem::path& path, const VolumeReadOptions& options = {},
                                         bool withRange = true) {
  return describeVolumeFile(medicalVolumeReaders(), path, options, withRange);
}
inline std::string supportedVolumeFileExtensions() { return medicalVolumeReaders().supportedText(); }

}  // namespace voxflow
