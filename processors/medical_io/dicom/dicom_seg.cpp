#include "medical_io/dicom/dicom_seg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include <gdcmReader.h>

#include "medical_io/dicom/dicom_cielab.h"
#include "medical_io/dicom/dicom_decode.h"
#include "medical_io/dicom/dicom_elements.h"
#include "medical_io/dicom/dicom_gdcm.h"
#include "medical_io/dicom/dicom_prescan.h"
#include "medical_io/segmentation/segment_layers.h"
#include "voxflow/data/label_table.h"
#include "voxflow/io/regular_file.h"
#include "voxflow/io/model_to_world.h"
#include "voxflow/io/size_limits.h"
#include "voxflow/io/voxel_buffer.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;
using gdcm::Tag;

using namespace dicom_tags;  // the shared ones (dicom_elements.h)
const Tag kSpacingBetweenSlices(0x0018, 0x0088),
    // The Segmentation module (PS3.3 C.8.20.2).
    kSegmentationType(0x0062, 0x0001), kSegmentSequence(0x0062, 0x0002), kSegmentNumber(0x0062, 0x0004),
    kSegmentLabel(0x0062, 0x0005), kCieLab(0x0062, 0x000D), kPropertyType(0x0062, 0x000F),
    kSegmentIdentification(0x0062, 0x000A), kReferencedSegment(0x0062, 0x000B), kMaxFractional(0x0062, 0x000E),
    kFractionalType(0x0062, 0x0010), kCodeValue(0x0008, 0x0100), kCodingScheme(0x0008, 0x0102),
    kCodeMeaning(0x0008, 0x0104);

// Direction cosines are written with 5-6 decimals (dicom_geometry.cpp).
constexpr double kDirectionTolerance = 1e-4;

std::string mm(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g mm", v);
  return text;
}

std::string segmentName(const DicomSegment& s) {
  return "segment " + std::to_string(s.number) + (s.label.empty() ? "" : " (\"" + s.label + "\")");
}

std::vector<double> positionOf(const gdcm::DataSet& item) { return numbersOf(item, kPosition, gdcm::VR::DS); }

bool finite(const std::vector<double>& v, std::size_t n) {
  return v.size() == n && std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

glm::vec4 colourOf(const DicomSegment& s) {
  if (!s.cielab) return LabelTable::defaultColor(s.number);
  return glm::vec4(dicomLabToSrgb(static_cast<std::uint16_t>(s.cielab->x), static_cast<std::uint16_t>(s.cielab->y),
                                  static_cast<std::uint16_t>(s.cielab->z)),
                   1.0f);
}

std::string codeOf(const gdcm::DataSet& item) {
  return textOf(item, kCodingScheme) + "^" + textOf(item, kCodeValue) + "^" + textOf(item, kCodeMeaning);
}

}  // namespace

DicomSegGrid segmentationGrid(const std::vector<DicomSegFrame>& frames, const std::string& where,
                              double spacingBetweenSlices, double sliceThickness) {
  if (frames.empty()) throw std::runtime_error(where + ": a segmentation without frames");
  const DicomSlice& first = frames.front().slice;
  for (const DicomSegFrame& f : frames) {
    if (!f.slice.hasPosition) throw std::runtime_error(where + ": " + f.slice.name + " has no Plane Position");
    if (glm::length(f.slice.rowDirection - first.rowDirection) > kDirectionTolerance ||
        glm::length(f.slice.columnDirection - first.columnDirection) > kDirectionTolerance)
      throw std::runtime_error(where + ": " + f.slice.name + " is not oriented as " + first.name +
                               " (Plane Orientation differs); a segmentation's frames must be one stack");
  }
  const glm::dvec3 r = glm::normalize(first.rowDirection), c = glm::normalize(first.columnDirection);
  if (!(std::fabs(glm::dot(r, c)) < 1e-3)) throw std::runtime_error(where + ": the Plane Orientation is not orthogonal");
  const glm::dvec3 n = glm::cross(r, c);
  std::vector<double> along(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) along[i] = glm::dot(frames[i].slice.position, n);
  std::vector<std::size_t> order(frames.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return along[a] < along[b]; });
  const std::size_t lowest = order.front();
  const double low = along[lowest], high = along[order.back()];
  // The step: the file's Spacing Between Slices, else the smallest gap
  // between distinct positions (frames of several segments share one).
  double step = spacingBetweenSlices > 0.0 && std::isfinite(spacingBetweenSlices) ? spacingBetweenSlices : 0.0;
  if (step == 0.0) {
    for (std::size_t k = 1; k < order.size(); ++k) {
      const double gap = along[order[k]] - along[order[k - 1]];
      if (gap > 1e-3 && (step == 0.0 || gap < step)) step = gap;
    }
  }
  const bool oneSlice = high - low <= 1e-3;
  if (oneSlice || step == 0.0)
    step = spacingBetweenSlices > 0.0 ? spacingBetweenSlices : sliceThickness > 0.0 ? sliceThickness : 1.0;
  // As dicom_geometry.cpp allows slices: 5 % of the step, at least 0.1 mm
  // (positions are often rounded to 0.1 mm).
  const double tolerance = std::max(0.05 * step, 0.1);
  // A file of two frames far apart with a tiny step would claim a grid of
  // millions of empty slices from a few bytes: the grid may have at most
  // 16 slices per frame (a real SEG covers its segments' extent; a tumour of
  // 3 frames spans a few slices, not the whole CT), and 2048 in any case.
  const double count = std::round((high - low) / step) + 1.0;
  const double most = std::max(2048.0, 16.0 * static_cast<double>(frames.size()));
  if (!(count <= most))
    throw std::runtime_error(where + ": the frames span " + mm(high - low) + " in steps of " + mm(step) + ": " +
                             (std::isfinite(count) ? std::to_string(static_cast<long long>(count)) : "too many") +
                             " slices for " + std::to_string(frames.size()) + " frames (at most " +
                             std::to_string(static_cast<long long>(most)) + ")");
  DicomSegGrid g;
  g.sliceOfFrame.resize(frames.size());
  const glm::dvec3 origin = frames[lowest].slice.position;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double k = std::round((along[i] - low) / step);
    const double off = along[i] - (low + k * step);
    if (std::fabs(off) > tolerance)
      throw std::runtime_error(where + ": " + frames[i].slice.name + " lies " + mm(std::fabs(off)) +
                               " off the grid of slices " + mm(step) + " apart from " + frames[lowest].slice.name +
                               "; a segmentation's frames must lie on one grid");
    const glm::dvec3 d = frames[i].slice.position - origin;
    const glm::dvec3 inPlane = d - glm::dot(d, n) * n;
    if (glm::length(inPlane) > tolerance)
      throw std::runtime_error(where + ": " + frames[i].slice.name + " is shifted " + mm(glm::length(inPlane)) +
                               " in its plane from " + frames[lowest].slice.name +
                               "; a segmentation's frames must lie on one grid");
    g.sliceOfFrame[i] = static_cast<int>(k);
  }
  g.dimensions = {first.columns, first.rows, static_cast<int>(count)};
  g.spacing = {first.pixelSpacing.x, first.pixelSpacing.y, step};
  g.modelToWorld = gridModelToWorld(glm::dmat3(r, c, n), g.spacing, origin, g.dimensions);
  return g;
}

DicomSegmentation scanDicomSegmentation(const std::filesystem::path& file) {
  io::prepareGdcm();
  InputFile opened(file, "DICOM file");
  std::istream& in = opened.stream();
  gdcm::Reader reader;
  reader.SetStream(in);
  if (!in || !reader.ReadUpToTag(kPixelData, {kPixelData}))
    throw std::runtime_error(file.string() + ": GDCM cannot read its header");
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  const std::string where = file.string();
  DicomSegmentation seg;
  seg.file = file;
  const double frames = numberOf(ds, kFrames, gdcm::VR::IS).value_or(1.0);
  if (!(frames >= 1.0 && frames <= 1e7 && frames == std::floor(frames)))
    throw std::runtime_error(where + ": Number of Frames is not a count of frames");
  seg.frames = static_cast<std::size_t>(frames);
  seg.columns = static_cast<int>(numberOf(ds, kColumns, gdcm::VR::US).value_or(0.0));
  seg.rows = static_cast<int>(numberOf(ds, kRows, gdcm::VR::US).value_or(0.0));
  if (seg.columns <= 0 || seg.rows <= 0) throw std::runtime_error(where + ": no image size (Rows/Columns)");
  if (numberOf(ds, kSamples, gdcm::VR::US).value_or(1.0) != 1.0)
    throw std::runtime_error(where + ": a segmentation with more than 1 sample per pixel");
  const std::string type = textOf(ds, kSegmentationType);
  const int bits = static_cast<int>(numberOf(ds, kBitsAllocated, gdcm::VR::US).value_or(0.0));
  if (type == "BINARY") {
    if (bits != 1) throw std::runtime_error(where + ": a BINARY segmentation of " + std::to_string(bits) + "-bit pixels (it is 1)");
  } else if (type == "FRACTIONAL") {
    if (bits != 8) throw std::runtime_error(where + ": a FRACTIONAL segmentation of " + std::to_string(bits) + "-bit pixels (it is 8)");
    seg.fractional = true;
    seg.fractionalType = textOf(ds, kFractionalType);
    const auto max = numberOf(ds, kMaxFractional, gdcm::VR::US);
    if (!max || *max < 1.0 || *max > 255.0)
      throw std::runtime_error(where + ": a FRACTIONAL segmentation needs a Maximum Fractional Value of 1..255");
    seg.maxFractional = static_cast<unsigned>(*max);
  } else {
    throw std::runtime_error(where + ": Segmentation Type '" + type + "'; Voxflow reads BINARY and FRACTIONAL");
  }

  const Items segments = itemsOf(ds, kSegmentSequence);
  if (segments.size() == 0) throw std::runtime_error(where + ": a segmentation without a Segment Sequence");
  std::map<unsigned, std::size_t> byNumber;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const gdcm::DataSet& item = segments.item(i);
    const auto number = numberOf(item, kSegmentNumber, gdcm::VR::US);
    if (!number || *number < 1.0 || *number > 65535.0 || *number != std::floor(*number))
      throw std::runtime_error(where + ": item " + std::to_string(i + 1) +
                               " of the Segment Sequence has no Segment Number of 1..65535");
    DicomSegment s;
    s.number = static_cast<unsigned>(*number);
    s.label = textOf(item, kSegmentLabel);
    const auto lab = numbersOf(item, kCieLab, gdcm::VR::US);
    if (lab.size() == 3) s.cielab = glm::uvec3(lab[0], lab[1], lab[2]);
    else if (!lab.empty())
      throw std::runtime_error(where + ": " + segmentName(s) + " has a Recommended Display CIELab Value of " +
                               std::to_string(lab.size()) + " values (it has 3)");
    if (const Items code = itemsOf(item, kPropertyType); code.size() > 0) s.terminology = codeOf(code.item(0));
    if (!byNumber.emplace(s.number, seg.segments.size()).second)
      throw std::runtime_error(where + ": the Segment Sequence lists segment " + std::to_string(s.number) + " twice");
    seg.segments.push_back(std::move(s));
  }

  const Items perFrame = itemsOf(ds, kPerFrame);
  if (perFrame.size() != seg.frames)
    throw std::runtime_error(where + ": Number of Frames is " + std::to_string(seg.frames) +
                             " but its Per-frame Functional Groups Sequence has " + std::to_string(perFrame.size()) +
                             " items");
  const Items shared = itemsOf(ds, kShared);
  const gdcm::DataSet* sharedItem = shared.size() > 0 ? &shared.item(0) : nullptr;
  double spacingBetween = 0.0, thickness = 0.0;
  for (std::size_t i = 0; i < seg.frames; ++i) {
    const gdcm::DataSet& pf = perFrame.item(i);
    DicomSegFrame f;
    f.slice.name = "frame " + std::to_string(i + 1);
    f.slice.columns = seg.columns;
    f.slice.rows = seg.rows;
    const Items position = macro(pf, sharedItem, kPlanePosition);
    const auto p = position.size() > 0 ? positionOf(position.item(0)) : std::vector<double>{};
    if (!finite(p, 3)) throw std::runtime_error(where + ": " + f.slice.name + " has no Plane Position (Image Position (Patient))");
    f.slice.position = {p[0], p[1], p[2]};
    f.slice.hasPosition = true;
    const Items orientation = macro(pf, sharedItem, kPlaneOrientation);
    const auto o = orientation.size() > 0 ? numbersOf(orientation.item(0), kOrientation, gdcm::VR::DS)
                                          : std::vector<double>{};
    if (!finite(o, 6)) throw std::runtime_error(where + ": " + f.slice.name + " has no Plane Orientation (Image Orientation (Patient))");
    f.slice.rowDirection = {o[0], o[1], o[2]};
    f.slice.columnDirection = {o[3], o[4], o[5]};
    const Items measures = macro(pf, sharedItem, kPixelMeasures);
    const auto ps = measures.size() > 0 ? numbersOf(measures.item(0), kPixelSpacing, gdcm::VR::DS)
                                        : std::vector<double>{};
    if (!finite(ps, 2) || ps[0] <= 0.0 || ps[1] <= 0.0)
      throw std::runtime_error(where + ": " + f.slice.name + " has no Pixel Spacing (Pixel Measures)");
    f.slice.pixelSpacing = {ps[1], ps[0]};  // (between rows, between columns) = (y, x)
    if (i > 0 && glm::length(f.slice.pixelSpacing - seg.frameInfo.front().slice.pixelSpacing) > 1e-6)
      throw std::runtime_error(where + ": " + f.slice.name + " has another Pixel Spacing than frame 1");
    if (i == 0) {
      spacingBetween = numberOf(measures.item(0), kSpacingBetweenSlices, gdcm::VR::DS).value_or(0.0);
      thickness = numberOf(measures.item(0), kSliceThickness, gdcm::VR::DS).value_or(0.0);
    }
    const Items id = macro(pf, sharedItem, kSegmentIdentification);
    const auto number = id.size() > 0 ? numberOf(id.item(0), kReferencedSegment, gdcm::VR::US) : std::nullopt;
    if (!number) throw std::runtime_error(where + ": " + f.slice.name + " names no segment (Segment Identification)");
    f.segment = static_cast<unsigned>(*number);
    if (!byNumber.contains(f.segment))
      throw std::runtime_error(where + ": " + f.slice.name + " belongs to segment " + std::to_string(f.segment) +
                               ", which the Segment Sequence does not list");
    seg.frameInfo.push_back(f);
  }
  seg.grid = segmentationGrid(seg.frameInfo, where, spacingBetween, thickness);
  return seg;
}

namespace {

// The frames' pixels, checked against the header before they are allocated.
std::vector<unsigned char> readSegmentationFrames(const DicomSegmentation& seg, const VolumeReadOptions& options) {
  const std::string where = seg.file.string();
  const std::size_t framePixels = static_cast<std::size_t>(seg.columns) * static_cast<std::size_t>(seg.rows);
  std::optional<io::DicomPixelDataSpan> span;
  if (auto problem = io::dicomElementProblem(seg.file, &span)) throw std::runtime_error(*problem);
  // The frames' pixels, one byte each (0/1 or the fractional value). The
  // pixel data's length is checked before anything is allocated for it.
  const auto allPixels = io::checkedProduct({framePixels, seg.frames});
  if (!allPixels) throw std::runtime_error(where + ": the frames' size overflows");
  if (!seg.fractional) {
    if (!span || span->encapsulated)
      throw std::runtime_error(where + ": 1-bit pixel data that is compressed or was not found; Voxflow reads it native");
    if (span->bigEndian) throw std::runtime_error(where + ": 1-bit pixel data in big endian; Voxflow reads it little endian");
    if (span->length < (*allPixels + 7) / 8)
      throw std::runtime_error(where + ": holds " + std::to_string(span->length) + " bytes of pixels, its " +
                               std::to_string(seg.frames) + " frames of 1 bit need " +
                               std::to_string((*allPixels + 7) / 8));
  } else if (span && !span->encapsulated && span->length < *allPixels) {
    throw std::runtime_error(where + ": holds " + std::to_string(span->length) + " bytes of pixels, its header says " +
                             std::to_string(*allPixels) + " (" + std::to_string(seg.frames) + " frames)");
  }
  io::checkAllocation(seg.file, 2 * *allPixels, "the " + std::to_string(seg.frames) + " segmentation frames");
  std::vector<unsigned char> values(*allPixels);
  options.report(0.0f, "reading " + seg.file.filename().string());
  if (!seg.fractional) {
    const std::uint64_t bytes = (*allPixels + 7) / 8;
    std::vector<char> packed(static_cast<std::size_t>(bytes));
    std::ifstream in(seg.file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(span->offset));
    in.read(packed.data(), static_cast<std::streamsize>(packed.size()));
    if (!in) throw std::runtime_error(where + ": cannot read its pixel data");
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = (static_cast<unsigned char>(packed[i / 8]) >> (i % 8)) & 1u;
  } else {
    DicomPixelFormat format;
    format.bitsAllocated = format.bitsStored = 8;
    std::vector<char> stored;
    if (span && !span->encapsulated) {
      stored.resize(values.size());
      std::ifstream in(seg.file, std::ios::binary);
      in.seekg(static_cast<std::streamoff>(span->offset));
      in.read(stored.data(), static_cast<std::streamsize>(stored.size()));
      if (!in) throw std::runtime_error(where + ": cannot read its pixel data");
    } else {
      stored = decodeDicomPixels(seg.file, format, seg.columns, seg.rows, seg.frames, span);
    }
    if (stored.size() < values.size())
      throw std::runtime_error(where + ": its pixel data decodes to fewer bytes than its " +
                               std::to_string(seg.frames) + " frames need");
    std::memcpy(values.data(), stored.data(), values.size());
  }
  return values;
}

}  // namespace

DicomSegLayers dicomSegmentationLayers(const DicomSegmentation& seg, const VolumeReadOptions& options,
                                       bool withValues) {
  DicomSegLayers out;
  std::vector<const DicomSegment*> sorted;
  for (const auto& s : seg.segments) sorted.push_back(&s);
  std::sort(sorted.begin(), sorted.end(),
            [](const DicomSegment* a, const DicomSegment* b) { return a->number < b->number; });
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const DicomSegment& s = *sorted[k];
    Label l;
    l.value = s.number;
    l.name = s.label.empty() ? "Segment " + std::to_string(s.number) : s.label;
    l.color = colourOf(s);
    l.terminology = s.terminology;
    out.labels.push_back(std::move(l));
    out.ordinal[s.number] = k;
  }
  // Which segments overlap: both non-zero at a voxel (a fractional one's
  // least value counts, so a layer's segments never share a voxel whatever
  // threshold makes the label map). Slice by slice; each pixel remembers
  // the first segment set there and, only where segments meet, the others,
  // so that every overlapping pair is found in one pass over the frames.
  const std::size_t framePixels = static_cast<std::size_t>(seg.columns) * static_cast<std::size_t>(seg.rows);
  std::map<int, std::vector<std::size_t>> framesOfSlice;
  std::map<int, unsigned> segmentOfSlice;  // a slice's first segment
  bool shared = false;                     // a slice holds frames of two segments: overlap is possible
  for (std::size_t f = 0; f < seg.frames; ++f) {
    const int z = seg.grid.sliceOfFrame[f];
    framesOfSlice[z].push_back(f);
    shared = shared || segmentOfSlice.emplace(z, seg.frameInfo[f].segment).first->second != seg.frameInfo[f].segment;
  }
  // Without such a slice the header alone says one layer (`voxflow info
  // --header-only` of a SEG of one segment reads no pixels).
  if (!shared && !withValues) return out;
  out.values = readSegmentationFrames(seg, options);
  if (!shared) return out;
  std::set<std::pair<std::size_t, std::size_t>> overlapping;  // ordinals, (higher, lower)
  std::vector<std::uint32_t> first(framePixels);              // ordinal + 1; 0: none yet
  for (const auto& [z, frames] : framesOfSlice) {
    std::fill(first.begin(), first.end(), 0u);
    std::map<std::size_t, std::vector<std::size_t>> others;  // pixel -> further segments there
    for (const std::size_t f : frames) {
      const std::size_t mine = out.ordinal.at(seg.frameInfo[f].segment);
      const unsigned char* v = out.values.data() + f * framePixels;
      for (std::size_t i = 0; i < framePixels; ++i) {
        if (!v[i]) continue;
        if (first[i] == 0) {
          first[i] = static_cast<std::uint32_t>(mine + 1);
          continue;
        }
        if (first[i] - 1 == mine) continue;
        std::vector<std::size_t>& more = others[i];
        std::vector<std::size_t> there = more;
        there.push_back(first[i] - 1);
        for (const std::size_t o : there) {
          if (o == mine) continue;
          const bool fresh = overlapping.emplace(std::max(o, mine), std::min(o, mine)).second;
          if (fresh && out.overlap.empty())
            out.overlap = segmentName(*sorted[std::min(o, mine)]) + " and " + segmentName(*sorted[std::max(o, mine)]) +
                          " overlap at voxel " + std::to_string(i % static_cast<std::size_t>(seg.columns)) + ", " +
                          std::to_string(i / static_cast<std::size_t>(seg.columns)) + ", " + std::to_string(z) +
                          " (" + seg.frameInfo[f].slice.name + ")";
        }
        if (std::find(more.begin(), more.end(), mine) == more.end()) more.push_back(mine);
      }
    }
  }
  const std::vector<int> layerOf = firstFitLayers(sorted.size(), [&](std::size_t i, std::size_t j) {
    return overlapping.contains({std::max(i, j), std::min(i, j)});
  });
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    out.labels[k].layer = layerOf[k];
    out.count = std::max(out.count, layerOf[k] + 1);
  }
  return out;
}

namespace {

// The layer to read: 0 for a SEG of one layer, the one chosen, or -1 for
// every layer at once (see dicom_seg.h).
int chosenLayer(const DicomSegmentation& seg, const DicomSegLayers& layers, const std::optional<std::string>& choice) {
  if (layers.count == 1) {
    if (choice && !choice->empty() && *choice != "0") chooseSegmentLayer(seg.file, *choice, layers.labels, 1);
    return 0;
  }
  if (!choice || choice->empty()) {
    checkLayerCount(seg.file, layers.labels, layers.count);
    return -1;
  }
  return chooseSegmentLayer(seg.file, *choice, layers.labels, layers.count);
}

}  // namespace

nlohmann::json describeDicomSegmentation(const DicomSegmentation& seg, const std::optional<std::string>& layerChoice,
                                         const VolumeReadOptions& options) {
  const DicomSegLayers layers = dicomSegmentationLayers(seg, options, false);
  const int layer = chosenLayer(seg, layers, layerChoice);
  const DicomSegGrid& g = seg.grid;
  nlohmann::json j;
  j["segmentation"] = seg.fractional ? "FRACTIONAL" : "BINARY";
  if (seg.fractional) {
    j["fractional_type"] = seg.fractionalType;
    j["maximum_fractional_value"] = seg.maxFractional;
  }
  j["frames"] = seg.frames;
  j["dimensions"] = {g.dimensions.x, g.dimensions.y, g.dimensions.z};
  j["timesteps"] = 1;
  j["spacing"] = {g.spacing.x, g.spacing.y, g.spacing.z};
  unsigned highest = 0;
  for (const auto& s : seg.segments) highest = std::max(highest, s.number);
  j["voxel_type"] = highest <= 255 ? "uint8" : "uint16";
  j["stored_type"] = seg.fractional ? "uint8" : "bit";
  j["channels"] = layer < 0 ? layers.count : 1;
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& s : seg.segments) {
    const glm::vec4 c = colourOf(s);
    segments.push_back({{"number", s.number},
                        {"label", s.label},
                        {"color", {c.r, c.g, c.b, c.a}},
                        {"terminology", s.terminology},
                        {"layer", layers.labels[layers.ordinal.at(s.number)].layer}});
  }
  j["segments"] = segments;
  j["layers"] = layers.count;
  if (!layers.overlap.empty()) j["overlap"] = layers.overlap;
  j["layer"] = layers.count == 1 ? std::string("single") : layer < 0 ? std::string("layers") : "layer " + std::to_string(layer);
  j["model_to_world"] = matrixJson(g.modelToWorld);
  j["coordinates"] = "LPS";
  return j;
}


VolumeSequence readDicomSegmentation(const DicomSegmentation& seg, const VolumeReadOptions& options,
                                     const std::optional<std::string>& layerChoice) {
  const std::string where = seg.file.string();
  const DicomSegGrid& g = seg.grid;
  const std::size_t framePixels = static_cast<std::size_t>(seg.columns) * static_cast<std::size_t>(seg.rows);
  const DicomSegLayers layers = dicomSegmentationLayers(seg, options, true);
  const int layer = chosenLayer(seg, layers, layerChoice);
  const std::vector<Label> labels = labelsOfLayer(layers.labels, layer);

  unsigned highest = 0;
  for (const auto& s : seg.segments) highest = std::max(highest, s.number);
  // The type is the whole SEG's, whichever layer is read, so that every
  // layer of one file reads as the same kind of volume.
  const VoxelType type = highest <= 255 ? VoxelType::UInt8 : VoxelType::UInt16;
  const std::size_t size = voxelSize(type);
  // Every layer at once: layer l is channel l of each voxel.
  const int channels = layer < 0 ? layers.count : 1;
  const auto total = io::checkedProduct(
      {framePixels, static_cast<std::uint64_t>(g.dimensions.z), size, static_cast<std::uint64_t>(channels)});
  if (!total) throw std::runtime_error(where + ": the label map's size overflows");
  io::checkAllocation(seg.file, *total, "the label map (" + std::to_string(g.dimensions.x) + "x" +
                                            std::to_string(g.dimensions.y) + "x" + std::to_string(g.dimensions.z) + ")");
  std::vector<std::byte> voxels = io::voxelBuffer(*total);
  for (std::size_t f = 0; f < seg.frames; ++f) {
    const unsigned number = seg.frameInfo[f].segment;
    const int layerOfFrame = layers.labels[layers.ordinal.at(number)].layer;
    if (layer >= 0 && layerOfFrame != layer) continue;
    const std::size_t channel = layer < 0 ? static_cast<std::size_t>(layerOfFrame) : 0;
    const std::size_t z = static_cast<std::size_t>(g.sliceOfFrame[f]);
    const unsigned char* v = layers.values.data() + f * framePixels;
    for (std::size_t i = 0; i < framePixels; ++i) {
      // Binary: set; fractional: at least half of Maximum Fractional Value.
      // The layer's segments do not overlap, so no voxel is written twice
      // with different segments.
      const bool in = seg.fractional ? 2u * v[i] >= seg.maxFractional : v[i] != 0;
      if (!in) continue;
      std::byte* voxel = voxels.data() + ((z * framePixels + i) * static_cast<std::size_t>(channels) + channel) * size;
      if (size == 1) *voxel = static_cast<std::byte>(number);
      else {
        const auto value = static_cast<std::uint16_t>(number);
        std::memcpy(voxel, &value, 2);
      }
    }
    options.report(static_cast<float>(f + 1) / static_cast<float>(seg.frames),
                   "placing " + seg.frameInfo[f].slice.name);
  }
  auto volume = std::make_shared<Volume>(g.dimensions, type, channels, std::move(voxels), glm::vec3(g.spacing));
  volume->setModelToWorld(glm::mat4(g.modelToWorld));
  volume->setLabels(std::make_shared<const LabelTable>(labels));
  options.report(1.0f, "read " + std::to_string(seg.frames) + " frames of " + std::to_string(labels.size()) +
                           " segments" +
                           (layers.count == 1 ? std::string()
                            : layer < 0       ? " in " + std::to_string(layers.count) + " layers"
                                              : " (layer " + std::to_string(layer) + ")"));
  applyReadOptions(seg.file, {volume}, options);
  return VolumeSequence::withSharedDataRange({volume}, {0.0});
}

}  // namespace voxflow
