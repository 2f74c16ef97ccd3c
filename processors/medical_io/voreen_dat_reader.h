#pragma once
// Voreen's .dat: a text header next to raw data, "Key: value" lines:
//
//   ObjectFileName: nucleon.raw     the data file (relative to the .dat);
//                                   each further ObjectFileName adds a time step
//   TimeStep:       0.5             time of the step named just before (s; optional)
//   Resolution:     41 41 41
//   SliceThickness: 1 1 1           spacing (mm)
//   Format:         UCHAR | USHORT | SHORT | FLOAT
//   ObjectModel:    I               intensity only (RGB/RGBA refused)
//   ByteOrder:      little | big    (optional, Voxflow's own; little by default)
//
// Other keys (TaggedFileName, NbrTags, ObjectType, GridType, Modality, ...)
// are ignored. A .dat with a voxflow-raw FILE.dat.json next to it is raw data
// described by that JSON instead (the CT head's matrix.dat).
#include "voxflow/io/raw_reader.h"
#include "voxflow/io/volume_reader.h"

namespace voxflow {

struct VoreenDatHeader {
  RawVolumeDescription description;
  std::vector<std::filesystem::path> dataFiles;  // one per time step
  std::string format;                             // "UCHAR", ...
};

VoreenDatHeader readVoreenDatHeader(const std::filesystem::path& path);

class VoreenDatReader final : public VolumeReader {
 public:
  const VolumeReaderInfo& info() const override;
  bool recognizes(std::span<const unsigned char> head) const override;
  nlohmann::json describe(const std::filesystem::path& path, const VolumeReadOptions& options) const override;
  VolumeSequence read(const std::filesystem::path& path, const VolumeReadOptions& options) const override;
};

}  // namespace voxflow
