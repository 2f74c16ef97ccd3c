#pragma once
// The animation's clock: a duration in seconds at a frame rate. Frame i
// shows time i / fps; there are round(duration * fps) frames, the end
// excluded, so a loop (an orbit back to its start) does not show its first
// picture twice.
namespace voxflow::animation {

struct AnimationClock {
  // At most this many frames (over 9 hours at 30 fps): a hostile duration
  // times fps must not overflow a frame number.
  static constexpr double kMaxFrames = 1e6;

  double duration = 1.0;  // seconds
  double fps = 25.0;

  int frameCount() const;
  double timeOfFrame(int frame) const { return frame / fps; }
  bool operator==(const AnimationClock&) const = default;
};

}  // namespace voxflow::animation
