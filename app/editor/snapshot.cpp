#include "snapshot.h"

#include <algorithm>
#include <map>
#include <set>

#include "voxflow/composite/composite.h"
#include "voxflow/workspace/missing_processor.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow::editor {
namespace {

using json = nlohmann::json;

std::optional<PropertyLink> parseLink(const json& l) {
  if (!l.is_object() || !l.value("from", json()).is_string() || !l.value("to", json()).is_string()) return std::nullopt;
  auto from = splitPath(l["from"].get<std::string>());
  auto to = splitPath(l["to"].get<std::string>());
  if (!from || !to) return std::nullopt;
  return PropertyLink{{from->first, from->second}, {to->first, to->second}, l.value("both", false)};
}

}  // namespace

std::vector<std::string> applySnapshot(Network& net, const json& ws, const ProcessorRegistry& registry,
                                       const SerializeContext& ctx) {
  std::vector<std::string> problems;
  const json processors = ws.value("processors", json::array());
  const json connections = ws.value("connections", json::array());
  const json links = ws.value("links", json::array());

  // 1. Processors: remove those not in the snapshot (or of another type), add the missing ones.
  std::map<std::string, const json*> wanted;
  for (const auto& entry : processors)
    if (entry.is_object() && entry.value("id", json()).is_string())
      wanted[entry["id"].get<std::string>()] = &entry;
  std::vector<std::string> toRemove;
  for (const auto& p : net.processors()) {
    auto it = wanted.find(p->id());
    if (it == wanted.end() || it->second->value("type", std::string()) != p->info().type) {
      toRemove.push_back(p->id());
    } else if (auto* c = dynamic_cast<const Composite*>(p.get()); c && c->savesInside()) {
      // A composite whose inside differs is made anew from the snapshot.
      const json inside = it->second->value("composite", json());
      if (json::parse(compositeToJson(*c, registry, ctx).dump()) != inside) toRemove.push_back(p->id());
    }
  }
  for (const auto& id : toRemove) net.remove(id);
  for (const auto& entry : processors) {
    const std::string id = entry.value("id", std::string()), type = entry.value("type", std::string());
    if (id.empty() || net.find(id)) continue;
    auto proc = registry.create(type);
    if (!proc) proc = std::make_unique<MissingProcessor>(nlohmann::ordered_json::parse(entry.dump()));  // kept, as on load
    if (auto* c = dynamic_cast<Composite*>(proc.get()); c && entry.contains("composite"))
      for (const auto& p : loadComposite(*c, entry["composite"], registry, ctx)) problems.push_back(id + ": " + p.toString());
    try {
      net.add(std::move(proc), id);
    } catch (const NetworkError& e) {
      problems.push_back(e.what());
    }
  }

  // 2. Links: drop the ones that should not be there, add the missing ones.
  std::vector<PropertyLink> wantedLinks;
  for (const auto& l : links)
    if (auto link = parseLink(l)) wantedLinks.push_back(*link);
  const std::vector<PropertyLink> existing = net.links();
  for (const auto& l : existing)
    if (std::find(wantedLinks.begin(), wantedLinks.end(), l) == wantedLinks.end()) net.removeLink(l);
  for (const auto& l : wantedLinks) {
    for (const auto* end : {&l.from, &l.to})
      if (auto* m = dynamic_cast<MissingProcessor*>(net.find(end->processor))) m->propertyFor(end->property);
    const auto& now = net.links();
    if (std::find(now.begin(), now.end(), l) != now.end()) continue;
    try {
      net.addLink(l);
    } catch (const NetworkError& e) {
      problems.push_back(e.what());
    }
  }

  // 3. Properties and editor data: only what differs is set, so only what
  //    changed is invalidated.
  for (const auto& entry : processors) {
    Processor* p = net.find(entry.value("id", std::string()));
    if (!p) continue;
    const json props = entry.value("properties", json::object());
    for (Property* prop : p->properties()) {
      if (prop->isDerived()) continue;  // recomputed, never saved
      const json target = props.contains(prop->id()) ? props[prop->id()] : prop->defaultJson(ctx);
      if (prop->toJson(ctx) == target) continue;
      if (auto err = prop->fromJson(target, ctx)) problems.push_back(p->id() + "." + prop->id() + ": " + *err);
    }
    p->editorData() = entry.value("editor", json::object());
  }

  // 4. Connections, per inport in the snapshot's order.
  std::map<Inport*, std::vector<Outport*>> wantedSources;
  for (const auto& c : connections) {
    if (!c.is_array() || c.size() != 2 || !c[0].is_string() || !c[1].is_string()) continue;
    Outport* out = net.findOutport(c[0].get<std::string>());
    Inport* in = net.findInport(c[1].get<std::string>());
    // A placeholder grows the ports its connections name, as on load.
    auto placeholder = [&](const json& path) {
      auto parts = splitPath(path.get<std::string>());
      return parts ? dynamic_cast<MissingProcessor*>(net.find(parts->first)) : nullptr;
    };
    if (auto* m = placeholder(c[0]); m && !out) out = &m->outportFor(splitPath(c[0].get<std::string>())->second, in);
    if (auto* m = placeholder(c[1]); m && !in) in = &m->inportFor(splitPath(c[1].get<std::string>())->second, out);
    if (!out || !in) {
      problems.push_back("connection " + c[0].get<std::string>() + " -> " + c[1].get<std::string>() +
                         ": a port is missing");
      continue;
    }
    wantedSources[in].push_back(out);
  }
  for (const auto& p : net.processors()) {
    for (Inport* in : p->inports()) {
      const std::vector<Outport*> want = wantedSources.count(in) ? wantedSources[in] : std::vector<Outport*>{};
      if (in->connections() == want) continue;
      const std::vector<Outport*> now = in->connections();
      for (Outport* o : now) net.disconnect(*o, *in);
      for (Outport* o : want) {
        try {
          net.connect(*o, *in);
        } catch (const NetworkError& e) {
          problems.push_back(e.what());
        }
      }
    }
  }
  // 5. What drives the time.
  std::vector<PropertyPath> time;
  const json t = ws.value("time", json());
  for (const auto& name : t.is_array() ? t : (t.is_string() ? json::array({t}) : json::array()))
    if (auto parts = name.is_string() ? splitPath(name.get<std::string>()) : std::nullopt)
      time.push_back({parts->first, parts->second});
  net.setTimeTargets(std::move(time));
  // 6. The editor's own data for the workspace (its layout).
  net.editorData() = ws.value("editor", json::object());
  return problems;
}

}  // namespace voxflow::editor
