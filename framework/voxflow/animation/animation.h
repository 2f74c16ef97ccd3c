#pragma once
// A workspace's animation: its clock, its property tracks and the network's
// time as a track. Saved as the workspace's "animation" section:
//
//   "animation": {"duration": 4, "fps": 25,
//     "tracks": [{"target": "raycaster.camera",
//                 "keys": [{"time": 0, "value": {...}, "interpolation": "catmull-rom", "easing": "in-out"}]}],
//     "time": {"frames_per_step": 2, "first": 0, "steps": 16}}   // or {"keys": [...]}
//
// A frame is made by setting every track's value (and the time step) on
// the network and evaluating it as `voxflow render` does.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "voxflow/animation/animation_clock.h"
#include "voxflow/animation/network_time_track.h"
#include "voxflow/animation/track.h"

namespace voxflow {
class Network;
struct Problem;
}  // namespace voxflow

namespace voxflow::animation {

struct Animation {
  AnimationClock clock;
  std::vector<Track> tracks;
  std::optional<NetworkTimeTrack> time;
  bool operator==(const Animation&) const = default;
};

// Reads the "animation" section; every problem is reported with its JSON
// pointer (under /animation) and what is kept is what was well formed.
Animation animationFromJson(const nlohmann::json& section, std::vector<Problem>& problems);
nlohmann::ordered_json animationToJson(const Animation& animation);

// Checks the tracks against `network`: each target resolves, each key's
// value has the shape its property's type blends and is accepted by the
// property itself (set and put back). Problems name the track and key.
void checkAnimation(const Animation& animation, Network& network, std::vector<Problem>& problems);

// Sets the network to `frame`: every track's value at the frame's time and
// the time step. Throws std::runtime_error naming the track that failed.
void applyAnimationFrame(const Animation& animation, Network& network, int frame);

}  // namespace voxflow::animation
