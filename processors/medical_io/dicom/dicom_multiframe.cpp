#include "medical_io/dicom/dicom_multiframe.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>

#include "medical_io/dicom/dicom_colour.h"
#include "medical_io/dicom/dicom_decode.h"
#include "medical_io/dicom/dicom_elements.h"
#include "medical_io/dicom/dicom_gdcm.h"
#include "medical_io/dicom/dicom_native.h"
#include "medical_io/dicom/dicom_prescan.h"
#include "voxflow/io/model_to_world.h"
#include "voxflow/io/size_limits.h"
#include "voxflow/io/voxel_buffer.h"
#include "voxflow/io/regular_file.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;
using Tag = gdcm::Tag;

using namespace dicom_tags;  // the shared ones (dicom_elements.h)
const Tag kBitsStored(0x0028, 0x0101), kPixelRepresentation(0x0028, 0x0103), kIntercept(0x0028, 0x1052),
    kSlope(0x0028, 0x1053), kFrameTime(0x0018, 0x1063), kFrameTimeVector(0x0018, 0x1065),
    kGridFrameOffsets(0x3004, 0x000C),
    // Functional groups (PS3.3 C.7.6.16).
    kValueTransformation(0x0028, 0x9145), kFrameContent(0x0020, 0x9111), kTemporalPositionIndex(0x0020, 0x9128),
    kDimensionIndexValues(0x0020, 0x9157), kDimensionIndex(0x0020, 0x9222),
    kDimensionIndexPointer(0x0020, 0x9165), kCardiacSync(0x0018, 0x9118), kTriggerDelay(0x0020, 0x9153),
    kTemporalPosition(0x0020, 0x9310), kTimeOffset(0x0020, 0x930D), kPhotometric(0x0028, 0x0004),
    kPlanarConfiguration(0x0028, 0x0006);

// Dimensions whose index is a time step: what a Dimension Index Pointer
// names in cardiac and dynamic enhanced files.
bool isTemporalAttribute(std::uint32_t tag) {
  switch (tag) {
    case 0x00209128u:  // Temporal Position Index
    case 0x00209153u:  // Nominal Cardiac Trigger Delay Time
    case 0x0020930Du:  // Temporal Position Time Offset
    case 0x00209241u:  // Nominal Percentage of Cardiac Phase
    case 0x00181060u:  // Trigger Time
      return true;
    default: return false;
  }
}

void setPosition(DicomSlice& s, const std::vector<double>& p) {
  if (p.size() == 3 && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) {
    s.position = {p[0], p[1], p[2]};
    s.hasPosition = true;
  }
}

void setOrientation(DicomSlice& s, const std::vector<double>& o) {
  if (o.size() == 6 && std::all_of(o.begin(), o.end(), [](double v) { return std::isfinite(v); })) {
    s.rowDirection = {o[0], o[1], o[2]};
    s.columnDirection = {o[3], o[4], o[5]};
  }
}

void setPixelSpacing(DicomSlice& s, const std::vector<double>& ps) {
  // Pixel Spacing is (between rows, between columns) = (y, x).
  if (ps.size() == 2 && ps[0] > 0 && ps[1] > 0 && std::isfinite(ps[0]) && std::isfinite(ps[1]))
    s.pixelSpacing = {ps[1], ps[0]};
}

DicomRescale rescaleOf(const gdcm::DataSet& ds, DicomRescale fallback) {
  DicomRescale r = fallback;
  if (auto s = numberOf(ds, kSlope, gdcm::VR::DS); s && *s != 0.0) r.slope = *s;
  if (auto i = numberOf(ds, kIntercept, gdcm::VR::DS)) r.intercept = *i;
  return r;
}

std::string frameName(std::size_t i) { return "frame " + std::to_string(i + 1); }

// Frames of an enhanced (functional groups) file.
void enhancedFrames(const fs::path& file, const gdcm::DataSet& ds, const DicomSlice& image, DicomRescale topRescale,
                    DicomMultiFrame& h) {
  const Items perFrame = itemsOf(ds, kPerFrame);
  if (perFrame.size() != h.frames) {
    throw std::runtime_error(file.string() + ": Number of Frames is " + std::to_string(h.frames) +
                             " but its Per-frame Functional Groups Sequence has " + std::to_string(perFrame.size()) +
                             " items");
  }
  const Items shared = itemsOf(ds, kShared);
  const gdcm::DataSet* sharedItem = shared.size() > 0 ? &shared.item(0) : nullptr;
  // Which Dimension Index Value, if any, counts time steps.
  std::optional<std::size_t> temporalDimension;
  const Items dimensions = itemsOf(ds, kDimensionIndex);
  for (std::size_t d = 0; d < dimensions.size() && !temporalDimension; ++d) {
    const auto pointer = numbersOf(dimensions.item(d), kDimensionIndexPointer, gdcm::VR::AT);
    if (pointer.size() == 1 && isTemporalAttribute(static_cast<std::uint32_t>(pointer[0]))) temporalDimension = d;
  }
  std::vector<DicomFrame> frames;
  double thickness = 0.0;
  bool cardiac = true, offsets = true;
  std::vector<std::optional<double>> delays, timeOffsets;
  for (std::size_t i = 0; i < h.frames; ++i) {
    const gdcm::DataSet& pf = perFrame.item(i);
    DicomFrame f;
    f.slice = image;
    f.slice.name = frameName(i);
    if (const Items pos = macro(pf, sharedItem, kPlanePosition); pos.size() > 0)
      setPosition(f.slice, numbersOf(pos.item(0), kPosition, gdcm::VR::DS));
    if (const Items o = macro(pf, sharedItem, kPlaneOrientation); o.size() > 0)
      setOrientation(f.slice, numbersOf(o.item(0), kOrientation, gdcm::VR::DS));
    if (const Items m = macro(pf, sharedItem, kPixelMeasures); m.size() > 0) {
      setPixelSpacing(f.slice, numbersOf(m.item(0), kPixelSpacing, gdcm::VR::DS));
      if (auto t = numberOf(m.item(0), kSliceThickness, gdcm::VR::DS); t && i == 0) thickness = *t;
    }
    DicomRescale r = topRescale;
    if (const Items v = macro(pf, sharedItem, kValueTransformation); v.size() > 0) r = rescaleOf(v.item(0), r);
    h.rescales.push_back(r);
    if (const Items c = itemsOf(pf, kFrameContent); c.size() > 0) {
      const auto values = numbersOf(c.item(0), kDimensionIndexValues, gdcm::VR::UL);
      if (temporalDimension && *temporalDimension < values.size()) f.temporalIndex = values[*temporalDimension];
      else if (auto t = numberOf(c.item(0), kTemporalPositionIndex, gdcm::VR::UL)) f.temporalIndex = *t;
    }
    std::optional<double> delay, offset;
    if (const Items c = macro(pf, sharedItem, kCardiacSync); c.size() > 0)
      delay = numberOf(c.item(0), kTriggerDelay, gdcm::VR::FD);
    if (const Items t = macro(pf, sharedItem, kTemporalPosition); t.size() > 0)
      offset = numberOf(t.item(0), kTimeOffset, gdcm::VR::FD);
    cardiac = cardiac && delay;
    offsets = offsets && offset;
    delays.push_back(delay);
    timeOffsets.push_back(offset);
    frames.push_back(f);
  }
  std::string source = "none: 1 s steps";
  for (std::size_t i = 0; i < h.frames; ++i) {
    if (cardiac) frames[i].time = *delays[i] * 1e-3;  // ms
    else if (offsets) frames[i].time = *timeOffsets[i];  // s
  }
  if (cardiac) source = "Nominal Cardiac Trigger Delay Time (0020,9153)";
  else if (offsets) source = "Temporal Position Time Offset (0020,930D)";
  h.layout = volumesFromFrames(frames, file.string(), thickness > 0.0 ? thickness : 1.0, source);
}

// Frames of an RT Dose grid: one image position, and each frame's distance
// along the slice normal in Grid Frame Offset Vector (PS3.3 C.8.8.3.2). The
// offsets are relative to the first frame when the first is 0, else
// coordinates along the normal whose first is the image's own: either way,
// frame i lies (offset i - offset 0) from the position. The frames are one
// 3D grid, placed and checked as slices are (dicom_geometry.h), not time.
void doseGridFrames(const fs::path& file, const std::vector<double>& offsets, const DicomSlice& image,
                    DicomRescale rescale, DicomMultiFrame& h) {
  h.rescales.assign(h.frames, rescale);
  if (!image.hasPosition)
    throw std::runtime_error(file.string() + ": an RT Dose grid (Grid Frame Offset Vector) needs an Image Position");
  const glm::dvec3 n = glm::normalize(glm::cross(image.rowDirection, image.columnDirection));
  std::vector<DicomFrame> frames;
  for (std::size_t i = 0; i < h.frames; ++i) {
    if (!std::isfinite(offsets[i]))
      throw std::runtime_error(file.string() + ": Grid Frame Offset Vector holds a value that is not a number");
    DicomFrame f;
    f.slice = image;
    f.slice.name = frameName(i);
    f.slice.position = image.position + (offsets[i] - offsets[0]) * n;
    frames.push_back(f);
  }
  h.layout = volumesFromFrames(frames, file.string(), 1.0, "none: one dose grid");
}

// Frames of a classic multi-frame file: one image, times per frame.
void cineFrames(const fs::path& file, const gdcm::DataSet& ds, DicomSlice image, DicomRescale rescale,
                DicomMultiFrame& h) {
  if (ds.FindDataElement(kGridFrameOffsets)) {
    const auto offsets = numbersOf(ds, kGridFrameOffsets, gdcm::VR::DS);
    if (offsets.size() != h.frames)
      throw std::runtime_error(file.string() + ": Number of Frames is " + std::to_string(h.frames) +
                               " but Grid Frame Offset Vector has " + std::to_string(offsets.size()) + " values");
    if (h.frames > 1) return doseGridFrames(file, offsets, image, rescale, h);
  }
  h.rescales.assign(h.frames, rescale);
  std::vector<double> times;
  std::string source = "none: 1 s steps";
  const auto vector = numbersOf(ds, kFrameTimeVector, gdcm::VR::DS);
  const auto frameTime = numberOf(ds, kFrameTime, gdcm::VR::DS);
  if (vector.size() == h.frames) {
    // Increments between frames in ms, the first one 0 (PS3.3 C.7.6.5.1.2).
    double t = 0.0;
    for (std::size_t i = 0; i < h.frames; ++i) {
      if (i > 0) t += vector[i] * 1e-3;
      times.push_back(t);
    }
    source = "Frame Time Vector (0018,1065)";
  } else if (frameTime && *frameTime > 0.0) {
    for (std::size_t i = 0; i < h.frames; ++i) times.push_back(static_cast<double>(i) * *frameTime * 1e-3);
    source = "Frame Time (0018,1063)";
  }
  image.name = frameName(0);
  const double thickness = numberOf(ds, kSliceThickness, gdcm::VR::DS).value_or(1.0);
  h.layout = cineFromFrames(image, h.frames, times, file.string(), thickness, source);
}

}  // namespace

// What the reader keeps per frame before reading pixels (its DicomFrame or
// DicomFrameStep, rescale and time), generously: bounds the frame table
// against the allocation limit.
constexpr std::uint64_t kFrameTableBytes = 512;

DicomMultiFrame scanMultiFrame(const std::filesystem::path& file) {
  io::prepareGdcm();
  // From the file, not memory: only the header is read, and a multi-frame
  // file's header is a few thousand elements.
  InputFile opened(file, "DICOM file");  // regular_file.h: checked on the descriptor read
  std::istream& in = opened.stream();
  gdcm::Reader reader;
  reader.SetStream(in);
  if (!in || !reader.ReadUpToTag(kPixelData, {kPixelData}))
    throw std::runtime_error(file.string() + ": GDCM cannot read its header");
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  DicomMultiFrame h;
  h.file = file;
  const double frames = numberOf(ds, kFrames, gdcm::VR::IS).value_or(1.0);
  if (!(frames >= 1.0 && frames <= 1e7 && frames == std::floor(frames)))
    throw std::runtime_error(file.string() + ": Number of Frames is not a count of frames");
  h.frames = static_cast<std::size_t>(frames);
  // Every frame takes at least one byte of the file (native pixels, or an
  // item of encapsulated ones), and each costs the reader a few hundred
  // bytes of frame table before any pixel is read: a 2 kB file claiming
  // ten million frames would allocate gigabytes in that table alone.
  std::error_code sizeError;
  const auto fileBytes = std::filesystem::file_size(file, sizeError);
  if (!sizeError && h.frames > fileBytes)
    throw std::runtime_error(file.string() + ": Number of Frames (" + std::to_string(h.frames) +
                             ") is more than the file's " + std::to_string(fileBytes) +
                             " bytes can hold (each frame takes at least one)");
  io::checkAllocation(file, static_cast<std::uint64_t>(h.frames) * kFrameTableBytes, "the table of frames");
  h.columns = static_cast<int>(numberOf(ds, kColumns, gdcm::VR::US).value_or(0.0));
  h.rows = static_cast<int>(numberOf(ds, kRows, gdcm::VR::US).value_or(0.0));
  if (h.columns <= 0 || h.rows <= 0) throw std::runtime_error(file.string() + ": no image size (Rows/Columns)");
  h.format.bitsAllocated = static_cast<int>(numberOf(ds, kBitsAllocated, gdcm::VR::US).value_or(16.0));
  h.format.bitsStored = static_cast<int>(numberOf(ds, kBitsStored, gdcm::VR::US).value_or(h.format.bitsAllocated));
  h.format.isSigned = numberOf(ds, kPixelRepresentation, gdcm::VR::US).value_or(0.0) == 1.0;
  if (h.format.bitsAllocated != 8 && h.format.bitsAllocated != 16 && h.format.bitsAllocated != 32) {
    throw std::runtime_error(file.string() + ": has " + std::to_string(h.format.bitsAllocated) +
                             "-bit pixels; 8, 16 and 32 are read");
  }
  if (h.format.bitsStored < 1 || h.format.bitsStored > h.format.bitsAllocated)
    h.format.bitsStored = h.format.bitsAllocated;
  h.colour = dicomColourOf(file.string(), static_cast<int>(numberOf(ds, kSamples, gdcm::VR::US).value_or(1.0)),
                           textOf(ds, kPhotometric),
                           static_cast<int>(numberOf(ds, kPlanarConfiguration, gdcm::VR::US).value_or(0.0)), h.format);

  DicomSlice image;
  image.columns = h.columns;
  image.rows = h.rows;
  setPosition(image, numbersOf(ds, kPosition, gdcm::VR::DS));
  setOrientation(image, numbersOf(ds, kOrientation, gdcm::VR::DS));
  setPixelSpacing(image, numbersOf(ds, kPixelSpacing, gdcm::VR::DS));
  const DicomRescale topRescale = rescaleOf(ds, DicomRescale{});
  h.enhanced = ds.FindDataElement(kPerFrame);
  if (h.enhanced) enhancedFrames(file, ds, image, topRescale, h);
  else cineFrames(file, ds, image, topRescale, h);
  if (h.colour) {
    // As for a series of colour slices (dicom_reader.cpp): colour is unscaled.
    for (const DicomRescale& r : h.rescales)
      if (!(r == DicomRescale{}))
        throw std::runtime_error(file.string() + ": has colour pixels with Rescale Slope " + std::to_string(r.slope) +
                                 " and Intercept " + std::to_string(r.intercept) + "; colour is read unscaled only");
    h.output = h.format.bitsAllocated == 8 ? VoxelType::UInt8 : VoxelType::UInt16;
  } else {
    h.output = dicomVoxelType(h.format, h.rescales);
  }
  return h;
}

nlohmann::json describeMultiFrame(const DicomMultiFrame& h) {
  const DicomGeometry& g = h.layout.steps.front().geometry;
  nlohmann::json j;
  j["multiframe"] = h.enhanced ? "enhanced" : "classic";
  j["frames"] = h.frames;
  j["dimensions"] = {g.dimensions.x, g.dimensions.y, g.dimensions.z};
  j["timesteps"] = h.layout.steps.size();
  nlohmann::json times = nlohmann::json::array();
  for (const auto& s : h.layout.steps) times.push_back(s.time);
  j["times"] = times;
  j["time_source"] = h.layout.timeSource;
  j["spacing"] = {g.spacing.x, g.spacing.y, g.spacing.z};
  j["voxel_type"] = voxelTypeName(h.output);
  j["stored_type"] = h.format.storedName();
  j["channels"] = h.colour ? 3 : 1;
  if (h.colour) {
    j["photometric_interpretation"] = h.colour->photometric;
    j["planar_configuration"] = h.colour->planar ? 1 : 0;
  }
  const bool same = std::all_of(h.rescales.begin(), h.rescales.end(),
                                [&](const DicomRescale& r) { return r == h.rescales.front(); });
  j["rescale"] = same ? nlohmann::json{{"slope", h.rescales.front().slope}, {"intercept", h.rescales.front().intercept}}
                      : nlohmann::json("per frame");
  j["model_to_world"] = matrixJson(g.modelToWorld);
  j["coordinates"] = "LPS";
  return j;
}

VolumeSequence readMultiFrame(const DicomMultiFrame& h, const VolumeReadOptions& options) {
  const std::string name = h.file.filename().string();
  const glm::ivec3 dims = h.layout.steps.front().geometry.dimensions;
  // A pixel's bytes, its channels side by side (colour: r, g, b, as
  // colourDicomFrames hands them over).
  const std::size_t channels = h.colour ? 3 : 1;
  const std::size_t outSize = voxelSize(h.output) * channels;
  const std::size_t storedSize = static_cast<std::size_t>(h.format.bitsAllocated / 8) * channels;
  const auto frameVoxels = io::checkedProduct({static_cast<std::uint64_t>(h.columns), static_cast<std::uint64_t>(h.rows)});
  const auto stored = frameVoxels ? io::checkedProduct({*frameVoxels, h.frames, storedSize}) : std::nullopt;
  const auto out = frameVoxels ? io::checkedProduct({*frameVoxels, h.frames, outSize}) : std::nullopt;
  if (!stored || !out) throw std::runtime_error(h.file.string() + ": the frames' size overflows");
  // Native pixels are read from the file a frame at a time, where the
  // pre-scan saw them (it walked the file before, so this is where GDCM
  // would read them too; dicom_native.h); compressed ones GDCM decodes as a
  // whole, and holds them as read meanwhile.
  std::optional<io::DicomPixelDataSpan> span;
  io::dicomElementProblem(h.file, &span);
  const std::size_t frameBytes = *frameVoxels * storedSize;
  std::optional<DicomNativePixels> native;
  if (!h.colour && span && nativeFramesReadable(*span, h.format, frameBytes))
    native.emplace(h.file, *span, h.format, h.columns, h.rows, h.frames);  // refuses a short value
  const bool direct = native.has_value();
  io::checkAllocation(h.file, direct ? *out + frameBytes : 2 * *stored + *out,
                      "the " + std::to_string(h.frames) + " frames of " + std::to_string(h.columns) + "x" +
                          std::to_string(h.rows) + " pixels" + (direct ? "" : " as stored, decoded and read"));
  std::vector<char> pixels;
  if (direct) {
    pixels.resize(frameBytes);
  } else {
    options.report(0.0f, "decoding " + name);
    pixels = h.colour ? colourDicomFrames(h.file, span, h.format, *h.colour, h.columns, h.rows, h.frames)
                      : decodeDicomPixels(h.file, h.format, h.columns, h.rows, h.frames, span);
  }
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  std::size_t done = 0;
  const std::size_t stepVoxels = *frameVoxels * static_cast<std::size_t>(dims.z);
  for (const DicomFrameStep& step : h.layout.steps) {
    std::vector<std::byte> voxels = io::voxelBuffer(stepVoxels * outSize);
    for (std::size_t k = 0; k < step.frames.size(); ++k, ++done) {
      const std::size_t f = step.frames[k];
      options.report(static_cast<float>(done) / static_cast<float>(h.frames), "reading " + name + " " + frameName(f));
      const char* frame = pixels.data() + (direct ? 0 : f * frameBytes);
      if (direct) native->readFrame(f, pixels.data());
      rescalePixels(frame, *frameVoxels * channels, h.format, h.rescales[f], h.output,
                    voxels.data() + k * *frameVoxels * outSize);
    }
    auto volume = std::make_shared<Volume>(dims, h.output, static_cast<int>(channels), std::move(voxels),
                                           glm::vec3(step.geometry.spacing));
    volume->setModelToWorld(glm::mat4(step.geometry.modelToWorld));
    steps.push_back(std::move(volume));
    times.push_back(step.time);
  }
  options.report(1.0f, "read " + std::to_string(h.frames) + " frames");
  applyReadOptions(h.file, steps, options);
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

}  // namespace voxflow
