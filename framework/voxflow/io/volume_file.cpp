#include "voxflow/io/volume_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "voxflow/io/model_to_world.h"
#include "voxflow/io/volume_series.h"

namespace voxflow {
namespace {

// Spacing is float; printing it as a double shows 0.9570311903953552. The
// shortest decimal that reads back as the same float is what the file said.
double tidy(double d) {
  const float f = static_cast<float>(d);
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, f).ptr;
  double out = f;
  std::from_chars(text, end, out);
  return out;
}

nlohmann::json tidy3(const nlohmann::json& a) {
  return {tidy(a[0].get<double>()), tidy(a[1].get<double>()), tidy(a[2].get<double>())};
}

// The labels of a label map's values present in any step, with their
// names and colours from the table (or a default name and colour), and
// their layer where the map has several (overlapping segments).
nlohmann::json presentLabels(const VolumeSequence& seq) {
  const int layers = seq.step(0)->channels();
  std::vector<std::vector<std::uint32_t>> values(static_cast<std::size_t>(layers));
  for (std::size_t i = 0; i < seq.size(); ++i) {
    for (int layer = 0; layer < layers; ++layer) {
      const auto present = seq.step(i)->distinctValues(layer);
      std::vector<std::uint32_t>& into = values[static_cast<std::size_t>(layer)];
      into.insert(into.end(), present.begin(), present.end());
    }
  }
  const LabelTable table = LabelTable::covering(values, *seq.step(0)->labels());
  nlohmann::json out = nlohmann::json::array();
  for (const Label& l : table.labels()) {
    nlohmann::json j{{"value", l.value}, {"name", l.name}, {"color", {l.color.r, l.color.g, l.color.b, l.color.a}}};
    if (layers > 1) j["layer"] = l.layer;
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace

VolumeSequence loadVolumeFile(const VolumeReaderRegistry& readers, const std::filesystem::path& path,
                              const VolumeReadOptions& options) {
  std::lock_guard lock(readers.readMutex());
  std::error_code ec;
  if (isNumberedPattern(path) && !std::filesystem::exists(path, ec))
    return loadVolumeSeries(readers, expandNumberedPattern(path), options);
  return readers.readerFor(path).read(path, options);
}

nlohmann::json describeVolumeFile(const VolumeReaderRegistry& readers, const std::filesystem::path& path,
                                  const VolumeReadOptions& options, bool withRange) {
  std::lock_guard lock(readers.readMutex());
  std::error_code ec;
  std::vector<std::filesystem::path> series;
  if (isNumberedPattern(path) && !std::filesystem::exists(path, ec)) series = expandNumberedPattern(path);
  const std::filesystem::path& first = series.empty() ? path : series.front();
  const VolumeReader& reader = readers.readerFor(first);
  nlohmann::json j{{"file", path.string()}};
  const nlohmann::json header = reader.describe(first, options);
  j.update(header);
  if (!series.empty()) {
    nlohmann::json names = nlohmann::json::array();
    for (const auto& f : series) names.push_back(f.string());
    j["files"] = names;
    j.erase("times");
    j["timesteps"] = j["timesteps"].get<std::size_t>() * series.size();  // checked when the data is read
  }
  j["spacing"] = tidy3(j["spacing"]);
  const auto& d = j["dimensions"];
  const auto& s = j["spacing"];
  j["world_extent"] = {tidy(d[0].get<double>() * s[0].get<double>()), tidy(d[1].get<double>() * s[1].get<double>()),
                       tidy(d[2].get<double>() * s[2].get<double>())};
  if (!j.contains("model_to_world")) {
    // Volume's default placement: scaled to the extent, centred at 0.
    glm::dmat4 m(1.0);
    for (int a = 0; a < 3; ++a) {
      const double e = d[a].get<double>() * s[a].get<double>();
      m[a][a] = e;
      m[3][a] = -0.5 * e;
    }
    j["model_to_world"] = matrixJson(m);
  }
  if (!j.contains("channels")) j["channels"] = 1;  // readers of colour or multi-channel data say otherwise
  if (!withRange) return j;
  VolumeReadOptions chosen = options;
  // The series the description chose among several is the one to read. (With
  // one series there is nothing to choose, and for a DICOM SEG alone the
  // option would choose one of its layers, dicom_seg.h.)
  if (j.contains("series_index") && chosen.series.empty() && j.contains("series") && j["series"].is_array() &&
      j["series"].size() > 1)
    chosen.series = std::to_string(j["series_index"].get<int>());
  const VolumeSequence seq = series.empty() ? reader.read(path, chosen) : loadVolumeSeries(readers, series, chosen);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    lo = std::min(lo, seq.step(i)->valueRange().x);
    hi = std::max(hi, seq.step(i)->valueRange().y);
  }
  if (seq.step(0)->voxelType() == VoxelType::Float32) {
    j["min"] = lo;
    j["max"] = hi;
  } else {
    j["min"] = static_cast<long long>(lo);
    j["max"] = static_cast<long long>(hi);
  }
  j["timesteps"] = seq.size();
  j["channels"] = seq.step(0)->channels();
  if (seq.step(0)->isLabelMap()) j["labels"] = presentLabels(seq);
  if (!j.contains("times")) {
    nlohmann::json times = nlohmann::json::array();
    for (std::size_t i = 0; i < seq.size(); ++i) times.push_back(seq.time(i));
    j["times"] = times;
  }
  return j;
}

}  // namespace voxflow
