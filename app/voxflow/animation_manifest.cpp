#include "animation_manifest.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "voxflow/io/atomic_file.h"

namespace voxflow::cli {

std::string contentHash(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::optional<AnimationManifest> AnimationManifest::read(const std::filesystem::path& dir) {
  const auto file = pathIn(dir);
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  try {
    const auto j = nlohmann::json::parse(text.str());
    if (j.value("format", "") != "voxflow-animation-export") throw std::runtime_error("not a Voxflow export manifest");
    AnimationManifest m;
    m.workspaceHash = j.at("workspace_hash").get<std::string>();
    m.animationHash = j.at("animation_hash").get<std::string>();
    m.request = j.at("request");
    for (const auto& f : j.at("done")) m.done.insert(f.get<int>());
    if (auto seconds = j.find("render_seconds"); seconds != j.end())
      for (const auto& [frame, s] : seconds->items()) m.renderSeconds[std::stoi(frame)] = s.get<double>();
    return m;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + " is malformed (" + e.what() + "); remove the folder to export afresh");
  }
}

void AnimationManifest::write(const std::filesystem::path& dir) const {
  nlohmann::ordered_json j;
  j["format"] = "voxflow-animation-export";
  j["workspace_hash"] = workspaceHash;
  j["animation_hash"] = animationHash;
  j["request"] = nlohmann::ordered_json::parse(request.dump());
  j["done"] = done;
  j["render_seconds"] = nlohmann::ordered_json::object();
  for (const auto& [frame, s] : renderSeconds) j["render_seconds"][std::to_string(frame)] = s;
  writeFileAtomically(pathIn(dir), j.dump(1) + "\n");
}

std::string AnimationManifest::differenceFrom(const AnimationManifest& now) const {
  if (workspaceHash != now.workspaceHash) return "the workspace file changed since this folder was exported";
  if (animationHash != now.animationHash) return "the workspace's animation changed since this folder was exported";
  if (request != now.request)
    return "it was exported with other options (" + request.dump() + ", now " + now.request.dump() + ")";
  return "";
}

}  // namespace voxflow::cli
