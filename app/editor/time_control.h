#pragma once
// The global time slider, with play/pause, speed and looping.
//
// It drives one integer property, the "time target" (proc.property): by
// default the first int property named "timestep" or "current" in the
// network (VolumeSource.timestep, a TimeStepSelector's current), or any int
// property the user picks. Other views follow it through property links, as
// everywhere else in the framework (link the target to each processor's
// time step). The range is the number of time steps of the volume sequence
// the target's processor produces or receives, if it has one, and the
// property's own range (capped at 0..99) otherwise.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "editor_actions.h"

namespace voxflow::editor {

class TimeControl {
 public:
  TimeControl(Document& document, EditorActions& actions, Log& log) : doc_(document), actions_(actions), log_(log) {}

  // Draws the bar into the current window and advances playback by `dt` seconds.
  void draw(double dt);
  bool isPlaying() const { return playing_; }
  void setPlaying(bool playing) { playing_ = playing; }
  // Steps per second while playing (at most one step per frame).
  void setSpeed(float stepsPerSecond) { speed_ = std::max(0.1f, stepsPerSecond); }
  // The same path as the slider: sets the target to `step` (clamped).
  void setTime(int step);
  // Chooses the target; empty: automatic. Throws ActionError for a path
  // that is not an int property.
  void setTarget(const std::string& path);
  // The target in use now (automatic or chosen), or empty when there is none.
  std::string target() const;
  // [first, last] step of the target.
  std::pair<int, int> range() const;

 private:
  static std::vector<std::string> candidates(const Network& net);

  Document& doc_;
  EditorActions& actions_;
  Log& log_;
  std::string chosen_;
  bool playing_ = false;
  bool loop_ = true;
  float speed_ = 4.0f;  // steps per second
  double accumulator_ = 0.0;
};

}  // namespace voxflow::editor
