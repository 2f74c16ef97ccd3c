#pragma once
// The global time slider, with play/pause, speed and looping.
//
// It drives the network's time (Network::timeProperties): the properties
// the workspace names in its "time" section, or else every property that
// offers itself as time (TimeStepSelector.current, MotionEdges.current).
// Choosing a target here sets the network's time targets, so it is saved
// with the workspace. The range is the number of time steps of the volume
// sequence the first target's processor receives or produces, if it has
// one, and the property's own range (capped at 0..99) otherwise.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "editor_actions.h"

namespace voxflow::editor {

class TimeControl {
 public:
  TimeControl(Document& document, EditorActions& actions, Log& log) : doc_(document), actions_(actions), log_(log) {}

  // Draws the bar into the current window and advances playback by `dt`
  // seconds. While `shown` is false (the last step's picture is still being
  // rendered over several frames, under the frame budget) playback holds:
  // every step is shown, none is superseded before its picture is done.
  void draw(double dt, bool shown = true);
  bool isPlaying() const { return playing_; }
  void setPlaying(bool playing) { playing_ = playing; }
  // Steps per second while playing (at most one step per frame).
  void setSpeed(float stepsPerSecond) { speed_ = std::max(0.1f, stepsPerSecond); }
  // The same path as the slider: sets the target to `step` (clamped).
  void setTime(int step);
  // Chooses the target; empty: automatic (what offers itself). Throws
  // ActionError for a path that is not an int property.
  void setTarget(const std::string& path);
  // The targets in use now ("proc.prop", automatic or chosen); empty when
  // nothing drives time.
  std::vector<std::string> targets() const;
  // [first, last] step of the target.
  std::pair<int, int> range() const;

 private:
  static std::vector<std::string> candidates(const Network& net);

  Document& doc_;
  EditorActions& actions_;
  Log& log_;
  bool playing_ = false;
  bool loop_ = true;
  float speed_ = 4.0f;  // steps per second
  double accumulator_ = 0.0;
};

}  // namespace voxflow::editor
