#pragma once
// A made-up volume format, ".vxt": a text file that a module outside the
// Voxflow tree teaches every part of Voxflow to read (VolumeSource,
// `voxflow info` and `formats`, the editor's file dialog, Python):
//
//   VOXTEXT 1
//   dimensions 3 2 2
//   spacing 1 1 2.5
//   0 1 2 3 4 5 6 7 8 9 10 11      (x fastest, then y, then z; float32 values)
#include "voxflow/io/volume_reader.h"

namespace voxtext {

class VoxtextReader : public voxflow::VolumeReader {
 public:
  const voxflow::VolumeReaderInfo& info() const override;
  bool recognizes(std::span<const unsigned char> head) const override;
  nlohmann::json describe(const std::filesystem::path& path, const voxflow::VolumeReadOptions& options) const override;
  voxflow::VolumeSequence read(const std::filesystem::path& path,
                               const voxflow::VolumeReadOptions& options) const override;
};

}  // namespace voxtext
