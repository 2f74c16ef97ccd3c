// The readers Voxflow ships, in the order content sniffing tries them.
#include "voxflow/io/dicom_reader.h"
#include "voxflow/io/metaimage_reader.h"
#include "voxflow/io/nifti_reader.h"
#include "voxflow/io/raw_file_reader.h"
#include "voxflow/io/voreen_dat_reader.h"
#include "voxflow/io/volume_reader_registry.h"

namespace voxflow {

VolumeReaderRegistry standardVolumeReaders() {
  VolumeReaderRegistry r;
  r.add(std::make_unique<NiftiReader>());
  r.add(std::make_unique<DicomReader>());
  r.add(std::make_unique<MetaImageReader>());
  r.add(std::make_unique<VoreenDatReader>());
  r.add(std::make_unique<RawFileReader>());
  return r;
}

}  // namespace voxflow
