#include "medical_io/nrrd/nrrd_layout.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <set>
#include <stdexcept>

#include "voxflow/data/volume.h"

namespace voxflow {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

// Kinds of axes that run through space or time; any other kind (list,
// vector, RGB-color, 3-vector, ...) is values per sample. "???" and "none"
// say nothing.
bool isDomainKind(const std::string& k) { return k == "domain" || k == "space" || k == "time"; }
bool saysNothing(const std::string& k) { return k.empty() || k == "???" || k == "none"; }
bool isValueKind(const std::string& k) { return !isDomainKind(k) && !saysNothing(k); }

// A sequence's frame times: its "axis N index values" when the index type
// is numeric and there is one number per frame, else 0, 1, 2, ...
std::vector<double> frameTimes(const NrrdHeader& h, int axis, int frames) {
  std::vector<double> times;
  const std::string prefix = "axis " + std::to_string(axis) + " index ";
  const auto values = h.keyValue(prefix + "values");
  if (h.keyValue(prefix + "type") == "numeric" && values) {
    std::istringstream in(*values);
    double v = 0;
    while (in >> v) times.push_back(v);
    const bool increasing = std::is_sorted(times.begin(), times.end()) &&
                            std::adjacent_find(times.begin(), times.end()) == times.end();
    if (!in.eof() || static_cast<int>(times.size()) != frames || !increasing) times.clear();
  }
  if (times.empty())
    for (int t = 0; t < frames; ++t) times.push_back(t);
  return times;
}

std::string kindOf(const NrrdHeader& h, int axis) {
  return h.kinds.empty() ? std::string() : h.kinds[static_cast<std::size_t>(axis)];
}

}  // namespace

NrrdLayout nrrdLayout(const std::filesystem::path& path, const NrrdHeader& h, bool segmentation) {
  const int d = h.dimension();
  if (d != 3 && d != 4) fail(path, "has dimension " + std::to_string(d) + "; 3D and 4D NRRD files are read");
  // Which axes are spatial, and whether a 4th is first or last.
  std::vector<int> spatial;
  bool first = false, last = false;
  if (!h.directions.empty()) {
    for (int a = 0; a < d; ++a)
      if (h.directions[static_cast<std::size_t>(a)]) spatial.push_back(a);
    if (d == 3 && spatial.size() != 3)
      fail(path, "has 'none' among the space directions of a 3D file; each of its three axes needs a direction");
    if (d == 4) {
      if (spatial == std::vector<int>{1, 2, 3}) first = true;
      else if (spatial == std::vector<int>{0, 1, 2}) last = true;
      else
        fail(path, "is 4D with space directions on " + std::to_string(spatial.size()) +
                       " axes; three spatial axes with the 4th axis first (channels) or last (time) are read");
    }
  } else if (d == 4) {
    const bool spatialMiddle = !isValueKind(kindOf(h, 1)) && !isValueKind(kindOf(h, 2));
    if (isValueKind(kindOf(h, 0)) && spatialMiddle && !isValueKind(kindOf(h, 3)))
      first = true;
    else if ((kindOf(h, 3) == "time" || kindOf(h, 3) == "domain") && isDomainKind(kindOf(h, 0)) && spatialMiddle)
      last = true;
    else
      fail(path, "is 4D but neither 'space directions' nor 'kinds' tell which axis is not spatial; a first axis of "
                 "kind list or vector (channels) or a last axis of kind time is read");
  }
  if (spatial.empty())
    spatial = first ? std::vector<int>{1, 2, 3} : std::vector<int>{0, 1, 2};
  if (first && kindOf(h, 0) == "time")
    fail(path, "has time as its first axis; a 4D time series must have time as its last (slowest) axis");
  if (last && isValueKind(kindOf(h, 3)))
    fail(path, "has a last axis of kind '" + kindOf(h, 3) +
                   "'; values per voxel (channels) must be the first (fastest) axis, time the last");

  NrrdLayout out;
  // A Slicer sequence names its frame axis in key/values; a first list axis
  // of frames must not be taken for channels.
  const bool sequenceFirst = d == 4 && h.keyValue("axis 0 index type").has_value();
  const bool sequenceLast = d == 4 && h.keyValue("axis 3 index type").has_value();
  if ((sequenceFirst && !first) || (sequenceLast && !last))
    fail(path, "names axis " + std::string(sequenceFirst ? "0" : "3") +
                   " as a sequence's frames ('index type') but that axis has a space direction");
  if (sequenceFirst && segmentation) fail(path, "is a sequence of segmentations; one segmentation per file is read");
  for (int c = 0; c < 3; ++c) out.dims[c] = static_cast<int>(h.sizes[static_cast<std::size_t>(spatial[c])]);
  if (sequenceFirst) {
    out.framesFirst = true;
    out.timesteps = static_cast<int>(h.sizes[0]);
    out.times = frameTimes(h, 0, out.timesteps);
  } else if (first) {
    out.hasFirstAxis = true;
    out.firstAxis = static_cast<int>(h.sizes[0]);
    if (!segmentation && out.firstAxis > Volume::kMaxChannels)
      fail(path, "has " + std::to_string(out.firstAxis) + " values per voxel (its first axis); at most " +
                     std::to_string(Volume::kMaxChannels) + " channels are read");
  }
  if (last && sequenceLast) {
    out.timesteps = static_cast<int>(h.sizes[3]);
    out.times = frameTimes(h, 3, out.timesteps);
  } else if (last) {
    out.timesteps = static_cast<int>(h.sizes[3]);
    const double step = h.spacings.size() == 4 && std::isfinite(h.spacings[3]) && h.spacings[3] > 0 ? h.spacings[3] : 1.0;
    const double start = h.axisMins.size() == 4 && std::isfinite(h.axisMins[3]) ? h.axisMins[3] : 0.0;
    for (int t = 0; t < out.timesteps; ++t) out.times.push_back(start + t * step);
  }

  if (!h.directions.empty()) {
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c) {
      const glm::dvec3 dir = *h.directions[static_cast<std::size_t>(spatial[c])];
      const double length = glm::length(dir);
      if (!(length > 0.0) || !std::isfinite(length))
        fail(path, "has a space direction of length 0 for axis " + std::to_string(spatial[c]));
      out.spacing[c] = static_cast<float>(length);
      m[c] = glm::dvec4(dir, 0.0);
    }
    if (h.origin) m[3] = glm::dvec4(*h.origin, 1.0);
    // Into LPS: RAS has x and y the other way round, LAS y.
    glm::dvec3 flip(1.0);
    if (h.space == "right-anterior-superior") flip = {-1.0, -1.0, 1.0};
    if (h.space == "left-anterior-superior") flip = {1.0, -1.0, 1.0};
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) m[c][r] *= flip[r];
    const double det = glm::determinant(glm::dmat3(m));
    if (!(std::fabs(det) > 0.0) || !std::isfinite(det))
      fail(path, "has space directions that span no volume (they are parallel)");
    out.indexToLps = m;
    const bool anatomical = h.space == "right-anterior-superior" || h.space == "left-anterior-superior" ||
                            h.space == "left-posterior-superior";
    out.coordinates = anatomical ? "LPS" : (h.space.empty() ? "unnamed 3D space" : h.space);
  } else {
    for (int c = 0; c < 3; ++c) {
      const std::size_t a = static_cast<std::size_t>(spatial[c]);
      const double s = h.spacings.empty() ? 1.0 : std::fabs(h.spacings[a]);
      out.spacing[c] = std::isfinite(s) && s > 0.0 ? static_cast<float>(s) : 1.0f;
    }
  }
  return out;
}

}  // namespace voxflow
