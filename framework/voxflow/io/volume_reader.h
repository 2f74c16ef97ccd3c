#pragma once
// One volume file format: what it is called, the extensions it claims, how to
// recognise it by content, a header-only description and the full read.
//
// Readers are kept by a VolumeReaderRegistry (volume_reader_registry.h) that
// its user owns; there is no global list. Every failure is a
// std::runtime_error naming the file and the problem, and nothing is printed.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "voxflow/data/volume_sequence.h"
#include "voxflow/io/part_read.h"

namespace voxflow {

struct VolumeReadOptions {
  // Which series to read where a file or folder holds several (DICOM): empty
  // means the only one (several are an error that lists them), a decimal
  // number is an index into the listed order, anything else a series UID.
  std::string series;
  // Keep the file's orientation but move each volume's centre to the world
  // origin (where default cameras look); false: the file's own placement.
  bool centred = false;
  // A label table to attach (VolumeSource's label_table): every step
  // becomes a label map with its names and colours, values it does not
  // name get "Label N" (labelMapTable); it replaces a table the file has.
  // Float and multi-channel volumes are refused. Null: the file's own.
  std::shared_ptr<const LabelTable> labelTable;
  // Read only a part of each step where the reader can (part_read.h: a
  // sort-last rank's brick); null: the whole. A reader that cannot ignores it.
  std::shared_ptr<PartRead> part;
  // Progress of a long read: fraction in [0,1] and what is being read.
  std::function<void(float, std::string_view)> progress;

  void report(float f, std::string_view what) const {
    if (progress) progress(f, what);
  }
};

// What every reader does to its steps before making the sequence: applies
// `centred` (unless a part was read: PartRead::place moved it as the whole)
// and attaches `labelTable`. (Here, so a reader never copies
// voxels to re-place or relabel them.) Throws std::runtime_error naming
// `path` when the table cannot be attached.
void applyReadOptions(const std::filesystem::path& path, const std::vector<std::shared_ptr<Volume>>& steps,
                      const VolumeReadOptions& options);

struct VolumeReaderInfo {
  std::string name;                     // "nifti", "dicom", ...: what `info` says as "format"
  std::vector<std::string> extensions;  // lower case, with the dot: ".nii", ".nii.gz"
  std::string reads;                    // one line for `voxflow formats`
  bool readsFolders = false;            // a folder is scanned for what it holds
};

class VolumeReader {
 public:
  virtual ~VolumeReader() = default;
  virtual const VolumeReaderInfo& info() const = 0;

  // Whether the first bytes of a file (up to 1024 of them, fewer for a short
  // file) are this format's: picks a reader for a file whose extension says
  // nothing. Readers without a signature return false.
  virtual bool recognizes(std::span<const unsigned char> /*head*/) const { return false; }

  // What the file holds, reading headers only where the format allows:
  // "format", "dimensions", "timesteps", "spacing", "voxel_type",
  // "model_to_world" (4x4, row-major, millimetres, LPS: +x left,
  // +y posterior, +z superior) and the format's own keys. No "min"/"max".
  virtual nlohmann::json describe(const std::filesystem::path& path, const VolumeReadOptions& options) const = 0;

  // Reads everything. Each step's modelToWorld() is the file's placement in
  // patient coordinates (LPS, mm) where the file says one, else Volume's
  // default (centred at the origin).
  virtual VolumeSequence read(const std::filesystem::path& path, const VolumeReadOptions& options) const = 0;
};

}  // namespace voxflow
