#include "volume_source/volume_source.h"

#include <algorithm>

#include <stdexcept>

#include "voxflow/io/raw_reader.h"
#include "voxflow/io/volume_file.h"
#include "voxflow/phantoms/phantom.h"

namespace voxflow {

const ProcessorInfo VolumeSource::processorInfo{
    "VolumeSource", "Volume Source", "Data Input",
    "Reads a volume or time series (NIfTI, DICOM series, raw; see `voxflow formats`) or makes a phantom with known geometry "
    "(moving golf ball, beating heart, vessel tree)."};

VolumeSource::VolumeSource() : Processor(processorInfo) {
  addPort(sequenceOut_);
  addPort(volumeOut_);
  for (Property* p : std::initializer_list<Property*>{&source_, &phantom_, &phantomSize_, &file_, &rawDimensions_,
                                                      &rawVoxelType_, &rawSpacing_, &rawBigEndian_,
                                                      &rawHeaderOffset_, &rawTimesteps_, &timestep_, &dicomSeries_,
                                                      &placement_})
    addProperty(*p);
  timestep_.setTimeOffer(Property::TimeOffer::OnlyIfNoOther);  // selectors downstream pick steps themselves
}

bool VolumeSource::sourceChanged() const {
  // What is read depends on these; `timestep` only picks a step of it.
  auto modified = [](std::initializer_list<const Property*> ps) {
    return std::any_of(ps.begin(), ps.end(), [](const Property* p) { return p->isModified(); });
  };
  if (source_.isModified()) return true;
  if (source_.is("phantom")) return modified({&phantom_, &phantomSize_});
  if (modified({&file_, &placement_})) return true;
  if (source_.is("file")) return modified({&dicomSeries_});
  return modified({&rawDimensions_, &rawVoxelType_, &rawSpacing_, &rawBigEndian_, &rawHeaderOffset_, &rawTimesteps_});
}

std::shared_ptr<const VolumeSequence> VolumeSource::load(EvaluationContext& ctx) const {
  auto report = [&](float f, const std::string& what) {
    if (ctx.progress) ctx.progress(f, what);
  };
  if (source_.is("phantom")) {
    auto which = phantomFromName(phantom_.get());
    if (!which) throw std::runtime_error("unknown phantom '" + phantom_.get() + "'");
    return std::make_shared<VolumeSequence>(makePhantom(*which, phantomSize_.get()));
  }
  const auto& path = file_.get();
  if (path.empty())
    throw std::runtime_error("no file chosen: set 'file' (supported: " + supportedVolumeFileExtensions() + ")");
  report(0.0f, "reading " + path.filename().string());
  std::shared_ptr<const VolumeSequence> result;
  if (source_.is("file")) {
    VolumeReadOptions options;
    options.series = dicomSeries_.get();
    options.progress = ctx.progress;
    options.centred = placement_.is("centred");
    result = std::make_shared<VolumeSequence>(loadVolumeFile(path, options));
  } else {
    RawVolumeDescription d;
    d.dims = rawDimensions_.get();
    d.voxelType = *voxelTypeFromName(rawVoxelType_.get());
    d.spacing = rawSpacing_.get();
    d.bigEndian = rawBigEndian_.get();
    d.headerOffset = static_cast<std::size_t>(rawHeaderOffset_.get());
    d.timesteps = rawTimesteps_.get();
    result = std::make_shared<VolumeSequence>(readRawVolume(path, d));
  }
  report(1.0f, "read " + path.filename().string());
  return result;
}

void VolumeSource::process(EvaluationContext& ctx) {
  if (!loaded_ || sourceChanged()) {
    loaded_.reset();
    loaded_ = load(ctx);
    ++loads_;
    sequenceOut_.setData(loaded_);
  } else if (!sequenceOut_.hasData()) {
    sequenceOut_.setData(loaded_);
  }
  const auto last = static_cast<int>(loaded_->size()) - 1;
  volumeOut_.setData(loaded_->step(static_cast<std::size_t>(std::clamp(timestep_.get(), 0, last))));
}

}  // namespace voxflow
