#include "volume/volume_source/volume_source.h"

#include <algorithm>
#include <stdexcept>

#include "voxflow/io/label_tables/label_table_file.h"
#include "voxflow/io/raw_reader.h"
#include "voxflow/io/volume_file.h"
#include "voxflow/workspace/input_policy.h"
#include "phantoms/phantom.h"

namespace voxflow {

const ProcessorInfo VolumeSource::processorInfo{
    "VolumeSource", "Volume Source", "Data Input",
    "Reads a volume or time series (NIfTI, DICOM series, raw; see `voxflow formats`) or makes a phantom with known geometry "
    "(moving golf ball, beating heart, vessel tree)."};

VolumeSource::VolumeSource(const VolumeReaderRegistry* readers) : Processor(processorInfo), readers_(readers) {
  addPort(sequenceOut_);
  addPort(volumeOut_);
  for (Property* p : std::initializer_list<Property*>{&source_, &phantom_, &phantomSize_, &file_, &rawDimensions_,
                                                      &rawVoxelType_, &rawSpacing_, &rawBigEndian_,
                                                      &rawHeaderOffset_, &rawTimesteps_, &timestep_, &dicomSeries_,
                                                      &placement_, &labelTable_})
    addProperty(*p);
  timestep_.setTimeOffer(Property::TimeOffer::OnlyIfNoOther);  // selectors downstream pick steps themselves
  // The editor's file dialog offers what the application's readers read
  // (every module's formats), and raw files.
  if (readers_) file_.setFilter(readers_->extensionFilter() + " .raw");
  // A DICOM series is a folder: the picker can choose one.
  file_.setTakesFolders(true);
  // Choosing a file reads it: a phantom source becomes a file source (a
  // raw source stays raw). The file stays visible for a phantom source so
  // that choosing one is how a newcomer gets there.
  file_.selects(source_, {"file", "raw"});
  phantom_.showWhen(source_.isOneOf({"phantom"}));
  phantomSize_.showWhen(source_.isOneOf({"phantom"}));
  dicomSeries_.showWhen(source_.isOneOf({"file"}));
  placement_.showWhen(source_.isOneOf({"file", "raw"}));
  labelTable_.showWhen(source_.isOneOf({"file", "raw"}));
  for (Property* p : std::initializer_list<Property*>{&rawDimensions_, &rawVoxelType_, &rawSpacing_, &rawBigEndian_,
                                                      &rawHeaderOffset_, &rawTimesteps_})
    p->showWhen(source_.isOneOf({"raw"}));
  source_.document(
      "Where the volumes come from: phantom makes a built-in phantom of known geometry in memory; file reads a file "
      "or folder through the volume readers (`voxflow formats` lists them); raw reads a headerless file described by "
      "the raw_* properties. Choosing a file turns a phantom source into a file source.");
  phantom_.document(
      "Which phantom: golfball (a dimpled ball rolling across the volume, 7 steps), heart (two beating ventricles in "
      "a torso with lungs, liver and spine, 8 steps), vessels (a branching vessel tree, one step), heart-labels "
      "(the heart's tissues as a label map with names and colours, the same steps and grid as heart) or channels "
      "(three spheres, one per channel of a three-channel volume, for the MultiChannelRayCaster).");
  phantomSize_.document(
      "Voxels along each axis of the phantom's cubic grid; its size in mm stays the same, so a larger grid is finer "
      "and slower to make and to render (n^3 bytes a step).",
      "voxels");
  file_.document(
      "The file or folder to read (a DICOM series is a folder); it is read again only when this or another property "
      "that decides what is read changes. Choosing one makes a phantom source a file source.");
  dicomSeries_.document(
      "Which series of a DICOM folder that holds several: its index in `voxflow info`'s list or its series UID. "
      "Empty reads the only series; a folder with several is then an error that lists them.");
  placement_.document(
      "centred: the file's orientation and spacing kept, the volume's centre moved to the world origin, where the "
      "default cameras look; file: where the file puts it (patient coordinates, LPS mm), so that volumes of one "
      "scan line up. A raw file has no placement of its own and is centred either way.");
  labelTable_.document(
      "A label-table file (Slicer .ctbl or .csv, ITK-SNAP label description, FreeSurfer LUT) that makes the volume a "
      "label map: its values are then categories with these names and colours (values it does not name get \"Label "
      "N\"), replacing a table the file has. Refused for float or multi-channel volumes and for a table that names "
      "none of the volume's labels. Empty: the file's own table, if any.");
  rawDimensions_.document("Voxels along x, y and z of each step of the raw file (x varies fastest in the file).",
                          "voxels");
  rawVoxelType_.document(
      "How the raw file stores a voxel: 8-bit unsigned, 16-bit signed or unsigned, or 32-bit float; the transfer "
      "functions see the values mapped from their range to [0,1].");
  rawSpacing_.document(
      "The size of a raw voxel along x, y and z: the volume's extent is dimensions times spacing, which gives its "
      "shape in every view.",
      "mm");
  rawBigEndian_.document("The raw file stores multi-byte voxels most significant byte first (no effect on uint8).");
  rawHeaderOffset_.document("Bytes to skip at the start of the raw file before the first voxel.", "bytes");
  rawTimesteps_.document(
      "How many volumes of raw_dimensions the raw file holds one after another: the time steps of the sequence. A "
      "file shorter than that is an error.",
      "steps");
  timestep_.document(
      "Which step the volume outport carries (clamped to the steps there are); the sequence outport always has every "
      "step and its consumers do not re-run when this changes. It is the network's time only where no "
      "TimeStepSelector or MotionEdges is.");
}

struct VolumeSource::Request {
  std::string source, phantom;
  int phantomSize = 0;
  std::filesystem::path file, labelTable;
  const VolumeReaderRegistry* readers = nullptr;
  VolumeReadOptions options;  // series, placement (progress set by the reader's caller)
  RawVolumeDescription raw;
};

VolumeSource::~VolumeSource() = default;

void VolumeSource::dropUnfinishedWork() { reading_.cancel(); }

void VolumeSource::readOnlyPart(std::shared_ptr<PartRead> part) { part_ = std::move(part); }

std::string VolumeSource::sourceKey() const {
  // What is read depends on these; `timestep` only picks a step of it.
  std::string key = source_.get();
  auto add = [&](std::initializer_list<const Property*> ps) {
    for (const Property* p : ps) key += "|" + p->toJson().dump();
  };
  if (source_.is("phantom")) {
    add({&phantom_, &phantomSize_});
    return key;
  }
  key += "|" + file_.get().string() + "|" + labelTable_.get().string() + (part_ ? "|part" : "");
  add({&placement_});
  if (source_.is("file")) add({&dicomSeries_});
  else add({&rawDimensions_, &rawVoxelType_, &rawSpacing_, &rawBigEndian_, &rawHeaderOffset_, &rawTimesteps_});
  return key;
}

VolumeSource::Request VolumeSource::request() const {
  Request r;
  r.source = source_.get();
  r.phantom = phantom_.get();
  r.phantomSize = phantomSize_.get();
  if (source_.is("phantom")) return r;
  r.file = file_.get();
  r.labelTable = labelTable_.get();
  r.readers = readers_;
  r.options.series = dicomSeries_.get();
  r.options.centred = placement_.is("centred");
  r.options.part = part_;
  r.raw.dims = rawDimensions_.get();
  r.raw.voxelType = *voxelTypeFromName(rawVoxelType_.get());
  r.raw.spacing = rawSpacing_.get();
  r.raw.bigEndian = rawBigEndian_.get();
  r.raw.headerOffset = static_cast<std::size_t>(rawHeaderOffset_.get());
  r.raw.timesteps = rawTimesteps_.get();
  return r;
}

std::shared_ptr<const VolumeSequence> VolumeSource::load(const Request& r,
                                                         const std::function<void(float, std::string_view)>& progress) {
  if (r.source == "phantom") {
    auto which = phantomFromName(r.phantom);
    if (!which) throw std::runtime_error("unknown phantom '" + r.phantom + "'");
    return std::make_shared<VolumeSequence>(makePhantom(*which, r.phantomSize));
  }
  if (r.source == "file" && !r.readers)
    throw std::runtime_error("this VolumeSource was made without volume readers (create it through the "
                             "application's ModuleRegistry, whose modules add them)");
  if (r.file.empty())
    throw std::runtime_error("no file chosen: set 'file'" +
                             (r.readers ? " (supported: " + r.readers->supportedText() + ")" : std::string()));
  auto report = [&](float f, const std::string& what) {
    if (progress) progress(f, what);
  };
  report(0.0f, "reading " + r.file.filename().string());
  VolumeReadOptions options = r.options;
  if (!r.labelTable.empty())
    options.labelTable = std::make_shared<const LabelTable>(readLabelTableFile(r.labelTable));
  std::shared_ptr<const VolumeSequence> result;
  if (r.source == "file") {
    options.progress = progress;
    result = std::make_shared<VolumeSequence>(loadVolumeFile(*r.readers, r.file, options));
  } else {
    result = std::make_shared<VolumeSequence>(readRawVolume(r.file, r.raw, options));
  }
  report(1.0f, "read " + r.file.filename().string());
  return result;
}

void VolumeSource::process(EvaluationContext& ctx) {
  const Request r = request();
  if (r.source != "phantom" && !r.file.empty()) checkInputPath(ctx, r.file);
  if (r.source != "phantom" && !r.labelTable.empty()) checkInputPath(ctx, r.labelTable);
  const std::string what =
      r.source == "phantom" ? "making the " + r.phantom + " phantom" : "reading " + r.file.filename().string();
  const auto answer = reading_.get(
      ctx, {sourceKey(), nullptr},
      [&] {
        return Reading::Work([r, inPlace = ctx.progress](BackgroundProgress* progress) {
          return load(r, progress ? progress->callback() : inPlace);
        });
      },
      what);
  if (!answer.result) {
    continueLater(answer.fraction, answer.what);
    return;
  }
  if (answer.fresh) ++loads_;
  const auto& loaded = *answer.result;
  sequenceOut_.setData(loaded);
  const auto last = static_cast<int>(loaded->size()) - 1;
  timestep_.setDataRange(0, last);  // the slider spans the steps there are
  volumeOut_.setData(loaded->step(static_cast<std::size_t>(std::clamp(timestep_.get(), 0, last))));
}

}  // namespace voxflow
