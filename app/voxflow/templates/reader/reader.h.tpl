#pragma once
// @NAME@: a volume reader for @EXT@ files.
//
// What it reads now is a placeholder format to replace with yours, kept so
// that the project builds, its test passes and the reader's duties are all
// in place:
//
//   @MAGIC@
//   dimensions X Y Z
//   spacing SX SY SZ           (mm)
//   then X*Y*Z float32 values as text, x fastest
//
// A reader's duties (voxflow/io/volume_reader.h): a name and the extensions
// it claims, an optional signature for files whose extension says nothing,
// a header-only describe(), and read(). Every failure is a
// std::runtime_error that names the file and the problem: never a guess,
// never a volume of other values than the file holds.
#include "voxflow/io/volume_reader.h"

namespace reader {

class @NAME@ : public voxflow::VolumeReader {
 public:
  const voxflow::VolumeReaderInfo& info() const override;
  bool recognizes(std::span<const unsigned char> head) const override;
  nlohmann::json describe(const std::filesystem::path& path, const voxflow::VolumeReadOptions& options) const override;
  voxflow::VolumeSequence read(const std::filesystem::path& path,
                               const voxflow::VolumeReadOptions& options) const override;
};

}  // namespace reader
