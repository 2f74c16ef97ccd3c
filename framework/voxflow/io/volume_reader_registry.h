#pragma once
// The volume readers an application knows, and picking one for a path:
// a folder goes to the first reader that scans folders (DICOM); a file to
// the reader whose extension it has (the longest match, so ".nii.gz" beats
// ".gz"), else to the first reader that recognises its first bytes.
//
// Part of the application's ModuleRegistry (plugin/module_registry.h): the
// medical_io module adds the readers Voxflow ships, plugins add theirs, and
// VolumeSource, `voxflow info` and `formats`, the editor's file dialog and
// Python all read through it, so a module's format works everywhere at once.
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "voxflow/io/volume_reader.h"

namespace voxflow {

class VolumeReaderRegistry {
 public:
  // `module` names who added the reader (`voxflow formats` shows it).
  void add(std::unique_ptr<VolumeReader> reader, std::string module = {});
  const std::vector<std::unique_ptr<VolumeReader>>& readers() const { return readers_; }
  // The module that added `reader` ("" when added without one).
  const std::string& moduleOf(const VolumeReader& reader) const;
  void removeOrigin(std::string_view module);

  // Throws std::runtime_error naming the path: not found, not a regular
  // file or folder, or no reader for it (listing what is supported).
  const VolumeReader& readerFor(const std::filesystem::path& path) const;
  // The reader claiming `path`'s extension, or null.
  const VolumeReader* readerForExtension(const std::filesystem::path& path) const;

  // Reads through a registry run one at a time (loadVolumeFile and
  // describeVolumeFile take this lock): the reader libraries (GDCM,
  // nifticlib) keep process-wide state, and the editor reads on threads.
  std::mutex& readMutex() const { return *readMutex_; }

  // ".nii, .nii.gz (nifti), .dcm (dicom), ..." for messages.
  std::string supportedText() const;
  // Every extension, space-separated, for file dialogs.
  std::string extensionFilter() const;

 private:
  std::vector<std::unique_ptr<VolumeReader>> readers_;
  std::vector<std::string> modules_;  // parallel to readers_
  std::shared_ptr<std::mutex> readMutex_ = std::make_shared<std::mutex>();  // shared_ptr: the registry stays movable
};

}  // namespace voxflow
