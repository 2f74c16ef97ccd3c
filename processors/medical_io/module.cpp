// The medical_io module: the volume file formats Voxflow reads. GDCM and
// nifticlib are linked here and nowhere else.
#include "medical_io/medical_readers.h"
#include "standard_modules.h"
#include "voxflow/plugin/module_registry.h"

namespace voxflow {
namespace {

void registerMedicalIo(ModuleRegistry& m) {
  for (auto& reader : makeMedicalReaders()) m.addVolumeReader(std::move(reader));
}

}  // namespace

const ModuleEntry& medicalIoModule() {
  static const ModuleEntry entry{kPluginAbiVersion, kCxxAbiTag, "medical_io",
                                 "volume readers: NIfTI, DICOM, NRRD (and Slicer .seg.nrrd), MetaImage, Voreen .dat, raw", 1, nullptr,
                                 &registerMedicalIo};
  return entry;
}

}  // namespace voxflow
