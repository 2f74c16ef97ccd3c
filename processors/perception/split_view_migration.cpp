// The perception module's migration from version 0: what workspace format
// version 2 changed for the paper's processors, now kept by the module that
// owns them (ModuleRegistry::addMigration) instead of the engine.
#include "perception/split_view_migration.h"

#include <algorithm>
#include <string>
#include <vector>

namespace voxflow {
namespace {

using json = nlohmann::json;

json* processorWithId(json& ws, const std::string& id) {
  for (auto& p : ws["processors"])
    if (p.is_object() && p.value("id", json()) == id) return &p;
  return nullptr;
}

std::string ownerOf(const json& path) {
  if (!path.is_string()) return {};
  const std::string s = path.get<std::string>();
  return s.substr(0, s.find('.'));
}

std::string portOf(const json& path) {
  const std::string s = path.is_string() ? path.get<std::string>() : std::string();
  const auto dot = s.find('.');
  return dot == std::string::npos ? std::string() : s.substr(dot + 1);
}

// The connection that feeds inport `to` ("proc.port"), or null.
json* feeding(json& ws, const std::string& to) {
  for (auto& c : ws["connections"])
    if (c.is_array() && c.size() == 2 && c[1] == to) return &c;
  return nullptr;
}

// Version 2 makes SplitView own its side renderer (so that it never writes
// a property of a processor upstream of it) and gives MotionEdges its inner
// SliceRenderer's property ids. A version-1 split view
//   source -> side RayCaster [-> Background] -> split.side
// becomes source -> split.volume, with the side renderer's properties (but
// its camera and clip plane, which the split view derives) and the
// background colour on the split view; links into the side renderer's
// camera and clip plane go (they are derived now).
}  // namespace

void splitViewOwnsItsSideRenderer(json& ws) {
  if (!ws.value("processors", json()).is_array()) return;
  if (!ws.contains("connections") || !ws["connections"].is_array()) ws["connections"] = json::array();
  if (!ws.contains("links") || !ws["links"].is_array()) ws["links"] = json::array();
  std::vector<std::string> removed;
  for (auto& split : ws["processors"]) {
    if (!split.is_object() || split.value("type", json()) != "SplitView") continue;
    const std::string id = split.value("id", std::string());
    json* side = feeding(ws, id + ".side");
    if (!side) continue;
    json* renderer = processorWithId(ws, ownerOf((*side)[0]));
    json* background = nullptr;
    if (renderer && renderer->value("type", json()) == "Background") {
      background = renderer;
      json* behind = feeding(ws, ownerOf((*side)[0]) + ".image");
      renderer = behind ? processorWithId(ws, ownerOf((*behind)[0])) : nullptr;
    }
    if (!renderer || renderer->value("type", json()) != "RayCaster") continue;
    const std::string rid = renderer->value("id", std::string());
    json& props = split["properties"];
    if (!props.is_object()) props = json::object();
    if (renderer->value("properties", json()).is_object())
      for (const auto& [key, value] : (*renderer)["properties"].items())
        if (key != "camera" && key != "clip_plane" && key != "clip_enabled" && !props.contains(key)) props[key] = value;
    if (background) {
      const json color = background->value("properties", json::object()).value("color", json());
      props["background_color"] = color.is_null() ? json{0.12, 0.12, 0.13, 1.0} : color;
    }
    const std::string bid = background ? background->value("id", std::string()) : std::string();
    json connections = json::array();
    for (auto& c : ws["connections"]) {
      if (!c.is_array() || c.size() != 2) {
        connections.push_back(c);
        continue;
      }
      const std::string from = ownerOf(c[0]), to = ownerOf(c[1]);
      if (to == rid && portOf(c[1]) == "volume") connections.push_back({c[0], id + ".volume"});
      else if (from != rid && to != rid && (bid.empty() || (from != bid && to != bid))) connections.push_back(c);
    }
    ws["connections"] = std::move(connections);
    json links = json::array();
    for (auto& l : ws["links"]) {
      if (!l.is_object()) {
        links.push_back(l);
        continue;
      }
      const std::string from = ownerOf(l.value("from", json())), to = ownerOf(l.value("to", json()));
      if (from == rid || to == rid) {
        const std::string prop = portOf(from == rid ? l["from"] : l["to"]);
        if (prop == "camera" || prop == "clip_plane" || prop == "clip_enabled") continue;
        (from == rid ? l["from"] : l["to"]) = id + "." + prop;
      }
      if (!bid.empty() && (from == bid || to == bid)) continue;
      links.push_back(l);
    }
    ws["links"] = std::move(links);
    removed.push_back(rid);
    if (background) removed.push_back(bid);
  }
  auto& list = ws["processors"];
  list.erase(std::remove_if(list.begin(), list.end(),
                            [&](const json& p) {
                              return p.is_object() && std::find(removed.begin(), removed.end(),
                                                                p.value("id", std::string())) != removed.end();
                            }),
             list.end());
  for (auto& p : list) {
    if (!p.is_object() || p.value("type", json()) != "MotionEdges" || !p.value("properties", json()).is_object()) continue;
    json& props = p["properties"];
    for (const auto& [from, to] : {std::pair{"slice_axis", "axis"}, {"slice_position", "position"}, {"slice_region", "region"}})
      if (props.contains(from)) {
        props[to] = props[from];
        props.erase(from);
      }
  }
}

}  // namespace voxflow
