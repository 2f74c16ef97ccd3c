#include "medical_io/medical_readers.h"

#include "medical_io/dicom/dicom_reader.h"
#include "medical_io/metaimage_reader.h"
#include "medical_io/nifti_reader.h"
#include "medical_io/nrrd/nrrd_reader.h"
#include "medical_io/raw_file_reader.h"
#include "medical_io/voreen_dat_reader.h"

namespace voxflow {

std::vector<std::unique_ptr<VolumeReader>> makeMedicalReaders() {
  std::vector<std::unique_ptr<VolumeReader>> r;
  r.push_back(std::make_unique<NiftiReader>());
  r.push_back(std::make_unique<DicomReader>());
  r.push_back(std::make_unique<NrrdReader>());
  r.push_back(std::make_unique<MetaImageReader>());
  r.push_back(std::make_unique<VoreenDatReader>());
  r.push_back(std::make_unique<RawFileReader>());
  return r;
}

VolumeReaderRegistry medicalVolumeReaders() {
  VolumeReaderRegistry registry;
  for (auto& reader : makeMedicalReaders()) registry.add(std::move(reader), "medical_io");
  return registry;
}

}  // namespace voxflow
