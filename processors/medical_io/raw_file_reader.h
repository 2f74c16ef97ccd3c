#pragma once
// The reader of volume_reader.h for raw voxels described in JSON:
//   .json            a voxflow-raw description (raw_description_json.h)
//   .raw             a raw file with its description next to it as FILE.json
// (.dat with a FILE.json next to it is read the same way by the Voreen .dat
// reader: data-cache/ct-head/matrix.dat + matrix.dat.json.)
#include "medical_io/raw_description_json.h"
#include "voxflow/io/volume_reader.h"

namespace voxflow {

// The description for `path`: the .json itself, or FILE.json next to a raw
// file. Throws, naming the file and showing what the sidecar should say.
RawVolumeFile rawFileFor(const std::filesystem::path& path);
// FILE.json, the sidecar that describes raw file FILE.
std::filesystem::path rawSidecarOf(const std::filesystem::path& raw);

// The header-only description of a raw volume ("format": "raw").
nlohmann::json describeRaw(const RawVolumeFile& raw);

class RawFileReader final : public VolumeReader {
 public:
  const VolumeReaderInfo& info() const override;
  nlohmann::json describe(const std::filesystem::path& path, const VolumeReadOptions& options) const override;
  VolumeSequence read(const std::filesystem::path& path, const VolumeReadOptions& options) const override;
};

}  // namespace voxflow
