#include "voxflow/io/volume_series.h"

#include <cmath>
#include <cstdio>
#include <regex>
#include <stdexcept>

namespace voxflow {
namespace {

const std::regex kPattern("%(0?[1-9])?d");

std::string dimsText(glm::ivec3 d) {
  return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

// Why `b` is not on `a`'s grid, or empty.
std::string gridDifference(const Volume& a, const Volume& b) {
  if (a.dimensions() != b.dimensions()) return "is " + dimsText(b.dimensions()) + ", not " + dimsText(a.dimensions());
  if (a.voxelType() != b.voxelType())
    return "holds " + std::string(voxelTypeName(b.voxelType())) + ", not " + std::string(voxelTypeName(a.voxelType()));
  const glm::vec3 ds = glm::abs(a.spacing() - b.spacing());
  if (ds.x > 1e-4f * a.spacing().x || ds.y > 1e-4f * a.spacing().y || ds.z > 1e-4f * a.spacing().z)
    return "has another spacing";
  const glm::mat4 am = a.modelToWorld(), bm = b.modelToWorld();
  for (int c = 0; c < 4; ++c)
    if (glm::length(am[c] - bm[c]) > 1e-3f) return "is placed elsewhere (its model-to-world differs)";
  return {};
}

}  // namespace

bool isNumberedPattern(const std::filesystem::path& path) {
  return std::regex_search(path.filename().string(), kPattern);
}

std::vector<std::filesystem::path> expandNumberedPattern(const std::filesystem::path& pattern) {
  const std::string name = pattern.filename().string();
  std::smatch m;
  if (!std::regex_search(name, m, kPattern)) throw std::runtime_error(pattern.string() + ": not a numbered pattern");
  const std::string spec = m.str(0);
  const auto at = [&](int i) {
    char number[32];
    std::snprintf(number, sizeof number, spec.c_str(), i);
    return pattern.parent_path() / (m.prefix().str() + number + m.suffix().str());
  };
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  const int first = std::filesystem::exists(at(0), ec) ? 0 : 1;
  for (int i = first; i < 100000 && std::filesystem::exists(at(i), ec); ++i) files.push_back(at(i));
  if (files.empty()) {
    throw std::runtime_error(pattern.string() + ": no file matches the numbered pattern (looked for " +
                             at(0).filename().string() + " and " + at(1).filename().string() + ")");
  }
  return files;
}

VolumeSequence loadVolumeSeries(const VolumeReaderRegistry& readers, const std::vector<std::filesystem::path>& files,
                                const VolumeReadOptions& options) {
  if (files.empty()) throw std::invalid_argument("loadVolumeSeries: no files");
  std::vector<std::shared_ptr<const Volume>> steps;
  std::vector<double> times;
  double next = 0.0;
  for (std::size_t f = 0; f < files.size(); ++f) {
    options.report(static_cast<float>(f) / static_cast<float>(files.size()), "reading " + files[f].filename().string());
    VolumeReadOptions one = options;
    one.progress = nullptr;
    one.part = nullptr;  // a file per step: each read whole (a rank keeps its brick of each)
    const VolumeSequence s = readers.readerFor(files[f]).read(files[f], one);
    const double step = s.size() > 1 ? s.time(1) - s.time(0) : 1.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!steps.empty()) {
        const std::string why = gridDifference(*steps.front(), *s.step(i));
        if (!why.empty()) {
          throw std::runtime_error(files[f].string() + ": " + why + " (compared with the first step, " +
                                   files[0].filename().string() + "); the steps of a series must share one grid");
        }
      }
      steps.push_back(s.step(i));
      times.push_back(next + s.time(i) - s.time(0));
    }
    next = times.back() + (step > 0.0 ? step : 1.0);
  }
  // One data range and one histogram for all steps, not one per file. Each
  // file's sequence is gone, so its steps are ours alone: set them on the
  // steps rather than copying voxels.
  std::vector<std::shared_ptr<Volume>> own;
  for (const auto& s : steps) own.push_back(std::const_pointer_cast<Volume>(s));
  return VolumeSequence::withSharedDataRange(std::move(own), std::move(times));
}

}  // namespace voxflow
