#include "volume/volume_source/volume_source.h"

#include <algorithm>
#include <stdexcept>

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
                                                      &placement_})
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
  for (Property* p : std::initializer_list<Property*>{&rawDimensions_, &rawVoxelType_, &rawSpacing_, &rawBigEndian_,
                                                      &rawHeaderOffset_, &rawTimesteps_})
    p->showWhen(source_.isOneOf({"raw"}));
}

struct VolumeSource::Request {
  std::string source, phantom;
  int phantomSize = 0;
  std::filesystem::path file;
  const VolumeReaderRegistry* readers = nullptr;
  VolumeReadOptions options;  // series, placement (progress set by the reader's caller)
  RawVolumeDescription raw;
};

VolumeSource::~VolumeSource() = default;

void VolumeSource::dropUnfinishedWork() { reading_.cancel(); }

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
  key += "|" + file_.get().string();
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
  r.readers = readers_;
  r.options.series = dicomSeries_.get();
  r.options.centred = placement_.is("centred");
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
  std::shared_ptr<const VolumeSequence> result;
  if (r.source == "file") {
    VolumeReadOptions options = r.options;
    options.progress = progress;
    result = std::make_shared<VolumeSequence>(loadVolumeFile(*r.readers, r.file, options));
  } else {
    result = std::make_shared<VolumeSequence>(readRawVolume(r.file, r.raw));
  }
  report(1.0f, "read " + r.file.filename().string());
  return result;
}

void VolumeSource::process(EvaluationContext& ctx) {
  const Request r = request();
  if (r.source != "phantom" && !r.file.empty()) checkInputPath(ctx, r.file);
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
