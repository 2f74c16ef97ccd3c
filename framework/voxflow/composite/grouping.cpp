#include "voxflow/composite/grouping.h"

#include <algorithm>
#include <map>
#include <set>

#include "voxflow/composite/composite.h"

namespace voxflow {
namespace {

std::string uniqueName(const std::string& base, const std::set<std::string>& taken) {
  if (!taken.count(base)) return base;
  for (int i = 2;; ++i)
    if (!taken.count(base + "_" + std::to_string(i))) return base + "_" + std::to_string(i);
}

struct Edge {
  std::string from, to;  // "processor.port"
};

}  // namespace

Composite& groupIntoComposite(Network& net, const std::vector<std::string>& ids, const std::string& compositeId) {
  if (ids.empty()) throw NetworkError("nothing to group: select processors first");
  std::set<std::string> members(ids.begin(), ids.end());
  // Each once: a second removal of the same id below would find nothing.
  if (members.size() != ids.size())
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (std::count(ids.begin(), ids.end(), ids[i]) > 1)
        throw NetworkError("cannot group: '" + ids[i] + "' is listed more than once");
  for (const auto& id : ids)
    if (!net.find(id)) throw NetworkError("cannot group: no processor '" + id + "'");
  std::vector<Edge> internal, incoming, outgoing;
  for (const auto& c : net.connections()) {
    const bool from = members.count(c.from->owner()->id()), to = members.count(c.to->owner()->id());
    if (from && to) internal.push_back({c.from->path(), c.to->path()});
    else if (to) incoming.push_back({c.from->path(), c.to->path()});
    else if (from) outgoing.push_back({c.from->path(), c.to->path()});
  }
  // A path out of the group and back in would make the composite feed itself.
  for (const auto& out : outgoing)
    for (const auto& in : incoming) {
      const Processor* after = net.findInport(out.to)->owner();
      const Processor* before = net.findOutport(in.from)->owner();
      if (after == before || net.isDownstream(*after, *before))
        throw NetworkError("cannot group: " + after->id() + " depends on the group and feeds it, so the group would feed itself");
    }
  std::vector<PropertyLink> innerLinks, crossing;
  for (const auto& l : net.links()) {
    const bool from = members.count(l.from.processor), to = members.count(l.to.processor);
    if (from && to) innerLinks.push_back(l);
    else if (from || to) crossing.push_back(l);
  }

  auto composite = std::make_unique<Composite>();
  Composite& c = *composite;
  glm::vec2 position(0.0f);
  int placed = 0;
  for (const auto& id : ids) {
    auto p = net.remove(id);
    const auto& e = p->editorData();
    if (e.contains("x") && e.contains("y") && e["x"].is_number() && e["y"].is_number()) {
      position += glm::vec2(e["x"].get<float>(), e["y"].get<float>());
      ++placed;
    }
    c.inner().add(std::move(p), id);
  }
  for (const auto& e : internal) c.inner().connect(e.from, e.to);
  for (const auto& l : innerLinks) c.inner().addLink(l);

  std::set<std::string> names;
  std::map<std::string, std::vector<std::string>> bySource;  // outside outport -> inner inports
  std::vector<std::string> sources;
  for (const auto& e : incoming) {
    if (!bySource.count(e.from)) sources.push_back(e.from);
    bySource[e.from].push_back(e.to);
  }
  std::vector<std::pair<std::string, std::string>> outerIn;  // source -> composite inport name
  for (const auto& s : sources) {
    const std::string name = uniqueName(splitPath(bySource[s].front())->second, names);
    names.insert(name);
    c.exposeInport(name, bySource[s]);
    outerIn.emplace_back(s, name);
  }
  names.clear();
  std::map<std::string, std::string> outName;  // inner outport -> composite outport name
  for (const auto& e : outgoing) {
    if (outName.count(e.from)) continue;
    const std::string name = uniqueName(splitPath(e.from)->second, names);
    names.insert(name);
    c.exposeOutport(name, e.from);
    outName[e.from] = name;
  }
  std::vector<PropertyLink> outerLinks;
  for (auto l : crossing) {
    PropertyPath& inside = members.count(l.from.processor) ? l.from : l.to;
    const std::string path = inside.toString();
    const auto paths = c.exposedPropertyPaths();
    if (std::find(paths.begin(), paths.end(), path) == paths.end()) c.exposeInnerProperty(path);
    inside.processor = "";  // filled with the composite's id below
    outerLinks.push_back(l);
  }
  // The members' own properties are the composite's too, grouped by member
  // (in the editor's panel): what could be set before grouping can be set
  // after it from outside. The first of several with one id is exposed (a
  // composite's properties have distinct ids); derived ones stay inside.
  for (const auto& id : ids)
    for (const Property* p : c.inner().find(id)->properties())
      if (!p->isDerived() && !c.property(p->id())) c.exposeInnerProperty(id + "." + p->id());
  if (placed > 0) c.editorData() = {{"x", position.x / placed}, {"y", position.y / placed}};

  Composite& added = static_cast<Composite&>(net.add(std::move(composite), compositeId));
  for (const auto& [source, name] : outerIn) net.connect(source, added.id() + "." + name);
  for (const auto& e : outgoing) net.connect(added.id() + "." + outName[e.from], e.to);
  for (auto l : outerLinks) {
    (l.from.processor.empty() ? l.from : l.to).processor = added.id();
    net.addLink(l);
  }
  return added;
}

std::vector<std::string> ungroupComposite(Network& net, const std::string& id) {
  auto* c = dynamic_cast<Composite*>(net.find(id));
  if (!c) {
    const Processor* p = net.find(id);
    throw NetworkError(p ? "cannot ungroup " + id + ": it is a " + p->info().type +
                               ", whose inside is made by its C++ code; only a Composite comes apart"
                         : "cannot ungroup: no processor '" + id + "'");
  }
  std::vector<Edge> incoming, outgoing;
  for (const auto& conn : net.connections()) {
    if (conn.to->owner() == c) incoming.push_back({conn.from->path(), conn.to->name()});
    else if (conn.from->owner() == c) outgoing.push_back({conn.from->name(), conn.to->path()});
  }
  std::vector<PropertyLink> outerLinks;
  for (const auto& l : net.links())
    if (l.from.processor == id || l.to.processor == id) outerLinks.push_back(l);
  std::map<std::string, std::string> innerPathOf;  // exposed property id -> inner path
  for (const auto& path : c->exposedPropertyPaths()) innerPathOf[splitPath(path)->second] = path;
  std::map<std::string, std::vector<std::string>> inportTargets;
  for (const auto& e : c->exposedInports()) inportTargets[e.outer->name()] = e.targets;
  std::map<std::string, std::string> outportSource;
  for (const auto& e : c->exposedOutports()) outportSource[e.outer->name()] = e.source;
  std::vector<Edge> internal;
  for (const auto& conn : c->inner().connections()) {
    const auto type = [](const Processor* p) { return p->info().type; };
    if (type(conn.from->owner()) != "CompositeInput" && type(conn.to->owner()) != "CompositeOutput")
      internal.push_back({conn.from->path(), conn.to->path()});
  }
  const std::vector<PropertyLink> innerLinks = c->inner().links();
  std::vector<std::string> innerIds;
  for (const auto& p : c->inner().processors())
    if (p->info().type != "CompositeInput" && p->info().type != "CompositeOutput") innerIds.push_back(p->id());

  auto owned = net.remove(id);
  auto& inside = static_cast<Composite&>(*owned).inner();
  std::map<std::string, std::string> newId;
  std::vector<std::string> result;
  for (const auto& innerId : innerIds) {
    auto p = inside.remove(innerId);
    Processor& added = net.add(std::move(p), net.find(innerId) ? net.uniqueId(innerId) : innerId);
    newId[innerId] = added.id();
    result.push_back(added.id());
  }
  auto map = [&](const std::string& path) {
    auto parts = splitPath(path);
    return newId.at(parts->first) + "." + parts->second;
  };
  auto mapProperty = [&](PropertyPath p) {
    p.processor = newId.at(p.processor);
    return p;
  };
  for (const auto& e : internal) net.connect(map(e.from), map(e.to));
  for (const auto& l : innerLinks) net.addLink({mapProperty(l.from), mapProperty(l.to), l.bidirectional});
  for (const auto& e : incoming)
    for (const auto& t : inportTargets[e.to]) net.connect(e.from, map(t));
  for (const auto& e : outgoing) net.connect(map(outportSource[e.from]), e.to);
  for (auto l : outerLinks) {
    for (PropertyPath* end : {&l.from, &l.to})
      if (end->processor == id) {
        auto parts = splitPath(innerPathOf.at(end->property));
        *end = {newId.at(parts->first), parts->second};
      }
    net.addLink(l);
  }
  return result;
}

}  // namespace voxflow
