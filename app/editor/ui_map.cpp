#include "ui_map.h"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "editor_app.h"
#include "ui_targets.h"

namespace voxflow::editor {

void UiMap::update(EditorApp& app) {
  using nlohmann::json;
  json map;
  json& targets = map["targets"] = json::object();
  for (const auto& [name, r] : uiTargets().current())
    targets[name] = {std::round(r.min.x), std::round(r.min.y), std::round(r.max.x), std::round(r.max.y)};
  json& nodes = map["nodes"] = json::object();
  json& outports = map["outports"] = json::object();
  json& inports = map["inports"] = json::object();
  json& status = map["status"] = json::object();
  auto point = [](glm::vec2 p) { return json::array({std::round(p.x), std::round(p.y)}); };
  Document& doc = app.document();
  for (const auto& p : doc.edited().processors()) {
    if (auto at = app.networkView().nodePosition(p->id())) nodes[p->id()] = point(*at);
    for (const auto* o : p->outports())
      if (auto at = app.networkView().portPosition(o->path(), true)) outports[o->path()] = point(*at);
    for (const auto* i : p->inports())
      if (auto at = app.networkView().portPosition(i->path(), false)) inports[i->path()] = point(*at);
  }
  for (const auto& p : doc.network().processors()) {
    const auto s = p->status();
    status[p->id()] = s.isError() ? "error" : s.isWorking() ? "working" : s.isReady() ? "ready" : "not-ready";
  }
  map["dirty"] = doc.isDirty();
  map["path"] = doc.path().string();
  const Processor* selected = app.selection().primary(doc.edited());
  map["selected"] = selected ? selected->id() : "";
  std::string text = map.dump();
  if (text == last_) return;
  const std::filesystem::path tmp = file_.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text << "\n";
    if (!out) return;  // tried again next frame
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file_, ec);
  if (!ec) last_ = std::move(text);
}

}  // namespace voxflow::editor
