#include "voxflow/animation/animation.h"

#include <cmath>
#include <stdexcept>

#include "voxflow/animation/property_target.h"
#include "voxflow/graph/network.h"
#include "voxflow/properties/property.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow::animation {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

struct Reader {
  std::vector<Problem>& problems;
  void add(const std::string& where, const std::string& what) { problems.push_back({"/animation" + where, what}); }

  std::optional<double> positive(const json& section, const char* name, double fallback) {
    auto it = section.find(name);
    if (it == section.end()) return fallback;
    if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() <= 0.0) {
      add(std::string("/") + name, std::string(name) + " must be a positive number of " +
                                       (std::string(name) == "fps" ? "frames per second" : "seconds") + ", not " +
                                       it->dump());
      return std::nullopt;
    }
    return it->get<double>();
  }

  std::vector<Key> keys(const json& list, const std::string& where) {
    std::vector<Key> out;
    if (!list.is_array()) {
      add(where, "keys must be a list of {\"time\", \"value\"} objects");
      return out;
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string at = where + "/" + std::to_string(i);
      const json& k = list[i];
      if (!k.is_object()) {
        add(at, "a key must be an object {\"time\", \"value\", \"interpolation\", \"easing\"}");
        continue;
      }
      for (const auto& [name, _] : k.items())
        if (name != "time" && name != "value" && name != "interpolation" && name != "easing")
          add(at + "/" + name, "unknown key field '" + name + "' (known: time, value, interpolation, easing)");
      Key key;
      auto t = k.find("time");
      if (t == k.end() || !t->is_number() || !std::isfinite(t->get<double>()) || t->get<double>() < 0.0) {
        add(at + "/time", "a key needs a \"time\" in seconds, >= 0");
        continue;
      }
      key.time = t->get<double>();
      if (!k.contains("value")) {
        add(at + "/value", "a key needs a \"value\"");
        continue;
      }
      key.value = k["value"];
      if (auto it = k.find("interpolation"); it != k.end()) {
        auto parsed = it->is_string() ? parseInterpolation(it->get<std::string>()) : std::nullopt;
        if (!parsed) {
          add(at + "/interpolation", it->dump() + " is not an interpolation (choose one of: step, linear, catmull-rom)");
          continue;
        }
        key.interpolation = *parsed;
      }
      if (auto it = k.find("easing"); it != k.end()) {
        auto parsed = it->is_string() ? parseEasing(it->get<std::string>()) : std::nullopt;
        if (!parsed) {
          add(at + "/easing", it->dump() + " is not an easing (choose one of: none, in, out, in-out)");
          continue;
        }
        key.easing = *parsed;
      }
      out.push_back(std::move(key));
    }
    return out;
  }
};

ojson keysToJson(const std::vector<Key>& keys) {
  ojson out = ojson::array();
  for (const auto& k : keys) {
    ojson entry;
    entry["time"] = k.time;
    entry["value"] = ojson::parse(k.value.dump());
    entry["interpolation"] = interpolationName(k.interpolation);
    entry["easing"] = easingName(k.easing);
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace

Animation animationFromJson(const json& section, std::vector<Problem>& problems) {
  Reader r{problems};
  Animation a;
  if (!section.is_object()) {
    r.add("", "must be an object {\"duration\", \"fps\", \"tracks\", \"time\"}, not " + jsonTypeName(section));
    return a;
  }
  for (const auto& [name, _] : section.items())
    if (name != "duration" && name != "fps" && name != "tracks" && name != "time")
      r.add("/" + name, "unknown field '" + name + "' (known: duration, fps, tracks, time)");
  if (auto d = r.positive(section, "duration", a.clock.duration)) a.clock.duration = *d;
  if (auto f = r.positive(section, "fps", a.clock.fps)) a.clock.fps = *f;
  if (a.clock.duration * a.clock.fps > AnimationClock::kMaxFrames) {
    r.add("/duration", "duration times fps is more than " + std::to_string(static_cast<int>(AnimationClock::kMaxFrames)) +
                           " frames");
    a.clock = AnimationClock{};
  }
  if (auto tracks = section.find("tracks"); tracks != section.end()) {
    if (!tracks->is_array()) r.add("/tracks", "must be a list of {\"target\", \"keys\"}");
    else
      for (std::size_t i = 0; i < tracks->size(); ++i) {
        const std::string at = "/tracks/" + std::to_string(i);
        const json& t = (*tracks)[i];
        if (!t.is_object() || !t.contains("target") || !t["target"].is_string()) {
          r.add(at, "a track needs a \"target\" \"processor.property\" and \"keys\"");
          continue;
        }
        for (const auto& [name, _] : t.items())
          if (name != "target" && name != "keys") r.add(at + "/" + name, "unknown track field '" + name + "'");
        Track track{t["target"].get<std::string>(), r.keys(t.value("keys", json::array()), at + "/keys")};
        track.sortKeys();
        a.tracks.push_back(std::move(track));
      }
  }
  if (auto time = section.find("time"); time != section.end()) {
    NetworkTimeTrack tt;
    bool ok = time->is_object();
    if (!ok) r.add("/time", "must be {\"frames_per_step\": N} or {\"keys\": [...]}");
    auto integer = [&](const char* name, int minimum) -> std::optional<int> {
      auto it = time->find(name);
      if (it == time->end()) return std::nullopt;
      if (!it->is_number_integer() || it->get<long long>() < minimum || it->get<long long>() > 1000000) {
        r.add(std::string("/time/") + name, std::string(name) + " must be a whole number >= " + std::to_string(minimum));
        ok = false;
        return std::nullopt;
      }
      return static_cast<int>(it->get<long long>());
    };
    if (ok) {
      for (const auto& [name, _] : time->items())
        if (name != "frames_per_step" && name != "first" && name != "steps" && name != "keys") {
          r.add("/time/" + name, "unknown field '" + name + "' (known: frames_per_step, first, steps, keys)");
          ok = false;
        }
      if (auto v = integer("frames_per_step", 1)) tt.framesPerStep = *v;
      if (auto v = integer("first", 0)) tt.firstStep = *v;
      tt.steps = integer("steps", 1);
      if (time->contains("keys")) tt.keys = r.keys((*time)["keys"], "/time/keys");
      if (ok && tt.framesPerStep == 0 && tt.keys.empty()) {
        r.add("/time", "needs \"frames_per_step\" or \"keys\"");
        ok = false;
      }
      if (ok && tt.framesPerStep > 0 && !tt.keys.empty()) {
        r.add("/time", "has both \"frames_per_step\" and \"keys\": choose one");
        ok = false;
      }
      Track sorted{"time", tt.keys};
      sorted.sortKeys();
      tt.keys = sorted.keys;
      for (std::size_t i = 0; i < tt.keys.size(); ++i)
        if (!tt.keys[i].value.is_number()) {
          r.add("/time/keys/" + std::to_string(i) + "/value", "a time key's value is a time step (a number)");
          ok = false;
        }
    }
    if (ok) a.time = tt;
  }
  return a;
}

nlohmann::ordered_json animationToJson(const Animation& a) {
  ojson out;
  out["duration"] = a.clock.duration;
  out["fps"] = a.clock.fps;
  out["tracks"] = ojson::array();
  for (const auto& t : a.tracks) out["tracks"].push_back({{"target", t.target}, {"keys", keysToJson(t.keys)}});
  if (a.time) {
    ojson time;
    if (a.time->framesPerStep > 0) time["frames_per_step"] = a.time->framesPerStep;
    if (a.time->firstStep != 0) time["first"] = a.time->firstStep;
    if (a.time->steps) time["steps"] = *a.time->steps;
    if (!a.time->keys.empty()) time["keys"] = keysToJson(a.time->keys);
    out["time"] = std::move(time);
  }
  return out;
}

void checkAnimation(const Animation& a, Network& net, std::vector<Problem>& problems) {
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    const Track& track = a.tracks[i];
    const std::string at = "/animation/tracks/" + std::to_string(i);
    const std::string named = " (track '" + track.target + "')";
    auto target = findPropertyTarget(net, track.target);
    if (!target.property) {
      problems.push_back({at + "/target", target.error});
      continue;
    }
    Property& prop = *target.property;
    if (prop.isDerived()) {
      problems.push_back({at + "/target", "'" + track.target + "' is derived (computed by its processor): it cannot be animated"});
      continue;
    }
    const ValueKind kind = valueKindOf(prop.typeName());
    const json saved = prop.toJson();
    for (std::size_t k = 0; k < track.keys.size(); ++k) {
      const Key& key = track.keys[k];
      const std::string keyAt = at + "/keys/" + std::to_string(k);
      if (kind == ValueKind::Discrete && key.interpolation != Interpolation::Step) {
        problems.push_back({keyAt + "/interpolation" + named, "a " + std::string(prop.typeName()) +
                                                                  " property can only step: use \"interpolation\": \"step\""});
        continue;
      }
      if (auto shape = checkValueShape(kind, key.value); !shape.empty()) {
        problems.push_back({keyAt + "/value" + named, shape});
        continue;
      }
      // The property is the one judge of its values (ranges, options, shapes).
      if (auto err = prop.fromJson(key.value)) problems.push_back({keyAt + "/value" + named, *err});
    }
    (void)prop.fromJson(saved);
  }
  if (a.time && net.timeProperties().empty())
    problems.push_back({"/animation/time", "animates the network's time, but nothing drives time in this network "
                                           "(no TimeStepSelector or MotionEdges, and no workspace \"time\")"});
}

void applyAnimationFrame(const Animation& a, Network& net, int frame) {
  const double time = a.clock.timeOfFrame(frame);
  if (a.time) {
    try {
      net.setTime(a.time->stepAt(frame, a.clock));
    } catch (const std::exception& e) {
      throw std::runtime_error("animation time at frame " + std::to_string(frame) + ": " + e.what());
    }
  }
  for (const auto& track : a.tracks) {
    auto target = findPropertyTarget(net, track.target);
    if (!target.property) throw std::runtime_error("animation track '" + track.target + "': " + target.error);
    const json value = track.valueAt(time, valueKindOf(target.property->typeName()));
    if (auto err = target.property->fromJson(value))
      throw std::runtime_error("animation track '" + track.target + "' at " + std::to_string(time) + " s: " + *err);
  }
}

}  // namespace voxflow::animation
