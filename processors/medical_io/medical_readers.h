#pragma once
// The volume readers of the medical_io module, in the order content sniffing
// tries them: NIfTI, DICOM, NRRD, MetaImage, Voreen .dat, raw with a JSON
// description. The module registers them into the application's
// VolumeReaderRegistry; code that reads files without an application (the
// module's tests, the fuzzers, the benchmarks) makes a registry of its own.
#include <memory>
#include <vector>

#include "voxflow/io/volume_reader_registry.h"

namespace voxflow {

std::vector<std::unique_ptr<VolumeReader>> makeMedicalReaders();
// A registry holding makeMedicalReaders(), attributed to "medical_io".
VolumeReaderRegistry medicalVolumeReaders();

}  // namespace voxflow
