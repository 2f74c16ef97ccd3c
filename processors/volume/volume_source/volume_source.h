#pragma once
// VolumeSource: where volumes enter a network. Reads a file or folder
// through the application's volume readers (every module's formats) (`voxflow formats` lists them: NIfTI,
// DICOM series, raw with a .json description, ...), a raw file described by
// the raw_* properties, or makes one of the built-in phantoms with known
// geometry (golf ball, heart, vessels).
//
// Outports:
//   sequence (VolumeSequence)  every time step (a 3D file is one step)
//   volume (Volume)            the step chosen by `timestep`
// Properties:
//   source        phantom | file | raw
//   phantom       golfball | heart | vessels | heart-labels (the heart's
//                 tissues as a label map) | channels (three spheres in
//                 three channels)     (source = phantom)
//   phantom_size  grid size of the phantom (n^3)
//   file          the file or folder to read       (source = file or raw)
//   dicom_series  which series of a DICOM folder: its index in `voxflow info`'s
//                 list or its UID; empty for the only one (source = file)
//   label_table   a label-table file (Slicer .ctbl/.csv, ITK-SNAP, FreeSurfer
//                 LUT) that makes the volume a label map with its names and
//                 colours, replacing the file's own table; empty: none
//                 (source = file or raw)
//   placement     centred: the file's orientation kept, its centre moved to
//                 the world origin, where the default cameras look;
//                 file: where the file puts it (patient coordinates, LPS mm)
//   raw_dimensions, raw_voxel_type, raw_spacing, raw_big_endian,
//   raw_header_offset, raw_timesteps               (source = raw)
//   timestep      which step `volume` shows (clamped to the steps there are);
//                 the network's time where no TimeStepSelector or MotionEdges
//                 is (their steps are the time otherwise). Changing it
//                 changes `volume` only: consumers of `sequence` do not re-run
//
// A file is read once per change of what to read; choosing another time
// step re-runs the source but reads nothing. A missing, unreadable or lying
// file is the error status, with the reader's reason.
//
// Under a deadline (the editor: EvaluationContext::deadline) the read runs
// on a thread of its own (async_computation.h): each evaluation polls it,
// the status is "working" with the reader's progress (the node's progress
// bar), the outports keep the previous volume until the new one is read, a
// change of what to read cancels the read under way and starts the new one,
// and cancel() (the node's button) stops it. Reads through one reader
// registry run one at a time (VolumeReaderRegistry::readMutex).
#include <memory>
#include <string>

#include "voxflow/graph/async_computation.h"
#include "voxflow/io/volume_reader_registry.h"
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/file_path_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/ports/volume_sequence_port.h"
#include "voxflow/graph/processor.h"
#include "voxflow/properties/string_property.h"

namespace voxflow {

class VolumeSource : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  // `readers`: the application's (ModuleRegistry::volumeReaders(), which
  // outlives every processor); null makes a source of phantoms and raw
  // files only (source = file reports that it has no readers).
  explicit VolumeSource(const VolumeReaderRegistry* readers = nullptr);
  ~VolumeSource() override;  // cancels a read under way and waits for its thread

  // Sort-last rendering (voxflow render --distributed): read only this
  // process's part of the file where its reader can (part_read.h; the
  // phantoms and some formats make or read the whole). Not a property: it is
  // the process's share of the work, not part of the workspace. Null: whole.
  void readOnlyPart(std::shared_ptr<PartRead> part);

  // How many reads or phantom generations happened (for tests of laziness).
  int loadCount() const { return loads_; }

 protected:
  void process(EvaluationContext& ctx) override;
  void dropUnfinishedWork() override;

 private:
  struct Request;  // what to read: the properties' values, for the reading thread
  using Reading = AsyncComputation<std::shared_ptr<const VolumeSequence>>;
  Request request() const;
  // The values of the properties that decide what is read: equal keys, the
  // same volume (a time step is chosen from it, not read).
  std::string sourceKey() const;
  static std::shared_ptr<const VolumeSequence> load(const Request& request,
                                                    const std::function<void(float, std::string_view)>& progress);

  VolumeSequenceOutport sequenceOut_{"sequence", "Every time step"};
  VolumeOutport volumeOut_{"volume", "The chosen time step"};
  OptionProperty source_{"source", "Source", {{"phantom", "Built-in phantom"}, {"file", "File"}, {"raw", "Raw file"}},
                         "phantom"};
  OptionProperty phantom_{"phantom", "Phantom",
                          {{"golfball", "Moving golf ball"}, {"heart", "Beating heart"}, {"vessels", "Vessel tree"},
                           {"heart-labels", "Beating heart, tissues as labels"},
                           {"heart-infarct", "Beating heart, tissues and an infarct as overlapping labels"},
                           {"channels", "Three spheres, one per channel"}},
                          "golfball"};
  IntProperty phantomSize_{"phantom_size", "Phantom size", 128, 16, 512};
  FilePathProperty file_{"file", "File", {}, ".nii .nii.gz .dcm .mhd .mha .dat .json .raw"};
  StringProperty dicomSeries_{"dicom_series", "DICOM series (index or UID)", ""};
  FilePathProperty labelTable_{"label_table", "Label table", {}, ".ctbl .txt .csv .lut"};
  OptionProperty placement_{"placement", "Placement",
                            {{"centred", "Centred at the origin"}, {"file", "As in the file (patient mm)"}},
                            "centred"};
  IVec3Property rawDimensions_{"raw_dimensions", "Raw dimensions", {1, 1, 1}, {1, 1, 1}, {4096, 4096, 4096}};
  OptionProperty rawVoxelType_{"raw_voxel_type", "Raw voxel type",
                               {{"uint8", "uint8"},
                                {"int16", "int16"},
                                {"uint16", "uint16"},
                                {"float32", "float32"},
                                {"uint32", "uint32"}},
                               "uint8"};
  Vec3Property rawSpacing_{"raw_spacing", "Raw spacing (mm)", {1, 1, 1}, {1e-4f, 1e-4f, 1e-4f}, {1e4f, 1e4f, 1e4f}};
  BoolProperty rawBigEndian_{"raw_big_endian", "Raw big-endian", false};
  IntProperty rawHeaderOffset_{"raw_header_offset", "Raw header offset (bytes)", 0, 0, 1 << 30};
  IntProperty rawTimesteps_{"raw_timesteps", "Raw time steps", 1, 1, 4096};
  IntProperty timestep_{"timestep", "Time step", 0, 0, 4095};

  const VolumeReaderRegistry* readers_;
  Reading reading_;  // the volume read for sourceKey(), and a read under way
  std::shared_ptr<PartRead> part_;
  int loads_ = 0;
};

}  // namespace voxflow
