#pragma once
// The volume readers an application knows, and picking one for a path:
// a folder goes to the first reader that scans folders (DICOM); a file to
// the reader whose extension it has (the longest match, so ".nii.gz" beats
// ".gz"), else to the first reader that recognises its first bytes.
//
// Owned by whoever reads (VolumeSource, the CLI); standardVolumeReaders()
// makes one with every reader Voxflow ships.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "voxflow/io/volume_reader.h"

namespace voxflow {

class VolumeReaderRegistry {
 public:
  void add(std::unique_ptr<VolumeReader> reader);
  const std::vector<std::unique_ptr<VolumeReader>>& readers() const { return readers_; }

  // Throws std::runtime_error naming the path: not found, not a regular
  // file or folder, or no reader for it (listing what is supported).
  const VolumeReader& readerFor(const std::filesystem::path& path) const;
  // The reader claiming `path`'s extension, or null.
  const VolumeReader* readerForExtension(const std::filesystem::path& path) const;

  // ".nii, .nii.gz (nifti), .dcm (dicom), ..." for messages.
  std::string supportedText() const;
  // Every extension, space-separated, for file dialogs.
  std::string extensionFilter() const;

 private:
  std::vector<std::unique_ptr<VolumeReader>> readers_;
};

// Every reader Voxflow ships: NIfTI, DICOM, MetaImage, Voreen .dat, raw.
VolumeReaderRegistry standardVolumeReaders();

}  // namespace voxflow
