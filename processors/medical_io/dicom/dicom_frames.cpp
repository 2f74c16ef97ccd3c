#include "medical_io/dicom/dicom_frames.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace voxflow {
namespace {

constexpr const char* kNoTimes = "none: 1 s steps";

std::string number(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// Whether two frames lie at one position (and so are different times or
// echoes of one place, not slices of one stack).
bool someShareAPosition(const std::vector<DicomFrame>& frames) {
  std::vector<glm::dvec3> p;
  for (const auto& f : frames) p.push_back(f.slice.position);
  std::sort(p.begin(), p.end(), [](const glm::dvec3& a, const glm::dvec3& b) {
    return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
  });
  for (std::size_t i = 1; i < p.size(); ++i)
    if (glm::length(p[i] - p[i - 1]) < 1e-3) return true;
  return false;
}

// Steps get the frames' times when every frame has one and they increase
// from step to step; else 1 s steps.
void assignTimes(DicomFrameLayout& layout, const std::vector<double>& stepTimes, const std::string& timeSource) {
  bool increasing = !stepTimes.empty() && stepTimes.size() == layout.steps.size();
  for (std::size_t k = 1; increasing && k < stepTimes.size(); ++k) increasing = stepTimes[k] > stepTimes[k - 1];
  for (std::size_t k = 0; increasing && k < stepTimes.size(); ++k) increasing = std::isfinite(stepTimes[k]);
  layout.timesKnown = increasing;
  layout.timeSource = increasing ? timeSource : kNoTimes;
  for (std::size_t k = 0; k < layout.steps.size(); ++k)
    layout.steps[k].time = increasing ? stepTimes[k] - stepTimes[0] : static_cast<double>(k);
}

}  // namespace

DicomFrameLayout volumesFromFrames(const std::vector<DicomFrame>& frames, const std::string& where,
                                   double sliceThickness, const std::string& timeSource) {
  if (frames.empty()) throw std::runtime_error(where + ": no frames");
  const bool allIndexed = std::all_of(frames.begin(), frames.end(), [](const DicomFrame& f) { return f.temporalIndex; });
  const bool allTimed = std::all_of(frames.begin(), frames.end(), [](const DicomFrame& f) {
    return f.time && std::isfinite(*f.time);
  });
  // The key that groups frames into steps, ascending.
  std::map<double, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    double key = 0.0;
    if (allIndexed) key = *frames[i].temporalIndex;
    else if (allTimed && someShareAPosition(frames)) key = *frames[i].time;
    groups[key].push_back(i);
  }
  DicomFrameLayout layout;
  std::vector<double> stepTimes;
  const std::size_t perStep = groups.begin()->second.size();
  for (const auto& [key, members] : groups) {
    if (members.size() != perStep) {
      throw std::runtime_error(where + ": time step " + std::to_string(layout.steps.size() + 1) + " (" +
                               (allIndexed ? "temporal index " : "time ") + number(key) + ") has " +
                               std::to_string(members.size()) + " frames, the first step " +
                               std::to_string(perStep) + " (" + frames[groups.begin()->second.front()].slice.name +
                               " ...); every step must be one whole stack");
    }
    std::vector<DicomSlice> slices;
    for (std::size_t i : members) slices.push_back(frames[i].slice);
    DicomFrameStep step;
    step.geometry = dicomGeometry(slices, where, sliceThickness);
    for (std::size_t k : step.geometry.order) step.frames.push_back(members[k]);
    if (allTimed) stepTimes.push_back(*frames[step.frames.front()].time);
    layout.steps.push_back(std::move(step));
  }
  assignTimes(layout, stepTimes, timeSource);
  return layout;
}

DicomFrameLayout cineFromFrames(const DicomSlice& image, std::size_t frames, const std::vector<double>& times,
                                const std::string& where, double sliceThickness, const std::string& timeSource) {
  if (frames == 0) throw std::runtime_error(where + ": no frames");
  const DicomGeometry g = dicomGeometry({image}, where, sliceThickness);
  DicomFrameLayout layout;
  for (std::size_t i = 0; i < frames; ++i) {
    DicomFrameStep step;
    step.frames = {i};
    step.geometry = g;
    layout.steps.push_back(std::move(step));
  }
  assignTimes(layout, times, timeSource);
  return layout;
}

}  // namespace voxflow
