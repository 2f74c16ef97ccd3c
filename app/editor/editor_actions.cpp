#include "editor_actions.h"

#include "voxflow/composite/composite.h"
#include "voxflow/composite/composite_processor.h"
#include "voxflow/composite/composite_file.h"
#include "voxflow/composite/grouping.h"
#include "voxflow/workspace/missing_processor.h"
#include "voxflow/workspace/workspace.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "voxflow/properties/json_number.h"

namespace voxflow::editor {
namespace {

// Whole numbers are stored as integers, so hand-edited workspaces stay tidy.
nlohmann::json coordinate(float v) {
  if (v == std::floor(v) && std::abs(v) < 1e9f) return static_cast<long long>(v);
  return v;
}

std::string listIds(const Network& net) {
  std::string s;
  for (auto& p : net.processors()) s += (s.empty() ? "" : ", ") + p->id();
  return s.empty() ? "none" : s;
}

}  // namespace

Processor& EditorActions::processor(const std::string& id) {
  Processor* p = doc_.edited().find(id);
  if (!p) throw ActionError("no processor '" + id + "' (the network has: " + listIds(doc_.edited()) + ")");
  return *p;
}

Property& EditorActions::property(const std::string& path) {
  auto parts = splitPath(path);
  if (!parts) throw ActionError("'" + path + "' is not of the form processor.property");
  Processor& p = processor(parts->first);
  Property* prop = p.property(parts->second);
  if (!prop) {
    std::string known;
    for (auto* q : p.properties()) known += (known.empty() ? "" : ", ") + q->id();
    throw ActionError(p.info().type + " '" + p.id() + "' has no property '" + parts->second + "' (it has: " +
                      (known.empty() ? "none" : known) + ")");
  }
  return *prop;
}

glm::vec2 EditorActions::positionOf(const Processor& p) {
  const auto& e = p.editorData();
  // Finite floats only (json_number.h): "x": 1e300 would be infinity.
  glm::vec2 at(0.0f);
  if (e.is_object() && e.contains("x") && e.contains("y") && !numberFromJson<float>(e["x"], at.x) &&
      !numberFromJson<float>(e["y"], at.y))
    return at;
  return {0.0f, 0.0f};
}

Processor& EditorActions::addProcessor(const std::string& type, const std::string& id,
                                       std::optional<glm::vec2> position) {
  auto proc = setup_.registry.create(type);
  if (!proc) {
    std::string known;
    for (auto* r : setup_.registry.all()) known += (known.empty() ? "" : ", ") + r->info->type;
    throw ActionError("unknown processor type '" + type + "' (registered: " + known + ")");
  }
  Processor* added = nullptr;
  try {
    added = &doc_.edited().add(std::move(proc), id);
  } catch (const NetworkError& e) {
    throw ActionError(e.what());
  }
  if (!position) {
    float maxY = -80.0f, x = 40.0f;
    for (const auto& p : doc_.edited().processors()) {
      if (p.get() == added) continue;
      const glm::vec2 q = positionOf(*p);
      if (q.y > maxY) {
        maxY = q.y;
        x = q.x;
      }
    }
    position = glm::vec2(x, maxY + 110.0f);
  }
  added->editorData() = {{"x", coordinate(position->x)}, {"y", coordinate(position->y)}};
  doc_.markChanged();
  log_.info("added " + type + " '" + added->id() + "'");
  return *added;
}

namespace {

// Why `id` may not be removed from inside the composite whose inside `net`
// is: its relays and the inner ports and properties it exposes are what the
// composite's own ports and properties are bound to, and removing one left
// them pointing at nothing.
std::optional<std::string> whyNotRemovableInside(const Network& net, const std::string& id) {
  const auto* composite = dynamic_cast<const CompositeProcessor*>(net.owner());
  if (!composite) return std::nullopt;
  const auto refuse = [&](const std::string& what) {
    return "cannot remove '" + id + "' from inside '" + composite->id() + "': " + what +
           "; leave the composite and ungroup it to change what it exposes";
  };
  const auto ownerOf = [](const std::string& path) { return path.substr(0, path.find('.')); };
  const Processor* p = net.find(id);
  if (p && (p->info().type == "CompositeInput" || p->info().type == "CompositeOutput"))
    return refuse("it relays one of the composite's ports");
  for (const auto& in : composite->exposedInports())
    for (const auto& target : in.targets)
      if (ownerOf(target) == id) return refuse(target + " is fed by the composite's inport '" + in.outer->name() + "'");
  for (const auto& out : composite->exposedOutports())
    if (ownerOf(out.source) == id) return refuse(out.source + " is the composite's outport '" + out.outer->name() + "'");
  for (const auto& path : composite->exposedPropertyPaths())
    if (ownerOf(path) == id) return refuse(path + " is one of the composite's properties");
  return std::nullopt;
}

}  // namespace

void EditorActions::removeProcessors(const std::vector<std::string>& ids) {
  for (const auto& id : ids) {
    processor(id);  // throws for an unknown id
    if (auto why = whyNotRemovableInside(doc_.edited(), id)) throw ActionError(*why);
  }
  for (const auto& id : ids) {
    if (!doc_.edited().find(id)) continue;  // listed twice
    doc_.edited().remove(id);
    log_.info("removed '" + id + "'");
  }
  if (!ids.empty()) doc_.markChanged();
}

void EditorActions::connect(Outport& from, Inport& to) {
  if (auto why = doc_.edited().whyNotConnectable(from, to)) throw ActionError(*why);
  try {
    doc_.edited().connect(from, to);
  } catch (const NetworkError& e) {
    throw ActionError(e.what());
  }
  doc_.markChanged();
  log_.info("connected " + from.path() + " -> " + to.path());
}

void EditorActions::connect(const std::string& fromPath, const std::string& toPath) {
  Outport* from = doc_.edited().findOutport(fromPath);
  Inport* to = doc_.edited().findInport(toPath);
  if (!from) throw ActionError("no outport '" + fromPath + "'");
  if (!to) throw ActionError("no inport '" + toPath + "'");
  connect(*from, *to);
}

void EditorActions::disconnect(Outport& from, Inport& to) {
  if (!doc_.edited().isConnected(from, to))
    throw ActionError(from.path() + " is not connected to " + to.path());
  doc_.edited().disconnect(from, to);
  doc_.markChanged();
  log_.info("disconnected " + from.path() + " -> " + to.path());
}

void EditorActions::insertIntoConnection(const std::string& id, const std::string& fromPath,
                                         const std::string& toPath) {
  Network& net = doc_.edited();
  Processor& p = processor(id);
  Outport* from = net.findOutport(fromPath);
  Inport* to = net.findInport(toPath);
  if (!from || !to || !net.isConnected(*from, *to)) throw ActionError(fromPath + " is not connected to " + toPath);
  net.disconnect(*from, *to);
  Inport* in = nullptr;
  Outport* out = nullptr;
  for (Inport* i : p.inports())
    if (!net.whyNotConnectable(*from, *i)) {
      in = i;
      break;
    }
  for (Outport* o : p.outports())
    if (!net.whyNotConnectable(*o, *to)) {
      out = o;
      break;
    }
  if (!in || !out) {
    net.connect(*from, *to);  // as it was
    throw ActionError("cannot put " + id + " between " + fromPath + " and " + toPath + ": " +
                      (!in ? "no inport of it takes " + std::string(from->dataType()) : "no outport of it gives " + std::string(to->dataType())));
  }
  try {
    net.connect(*from, *in);
    net.connect(*out, *to);
  } catch (const NetworkError& e) {
    if (in->isConnected()) net.disconnect(*from, *in);
    if (net.isConnected(*out, *to)) net.disconnect(*out, *to);
    net.connect(*from, *to);
    throw ActionError(e.what());
  }
  doc_.markChanged();
  log_.info("inserted " + id + " into " + fromPath + " -> " + toPath + " (" + from->path() + " -> " + in->path() +
            ", " + out->path() + " -> " + to->path() + ")");
}

void EditorActions::disconnect(const std::string& fromPath, const std::string& toPath) {
  Outport* from = doc_.edited().findOutport(fromPath);
  Inport* to = doc_.edited().findInport(toPath);
  if (!from) throw ActionError("no outport '" + fromPath + "'");
  if (!to) throw ActionError("no inport '" + toPath + "'");
  disconnect(*from, *to);
}

void EditorActions::addLink(const std::string& fromPath, const std::string& toPath, bool bidirectional) {
  auto from = splitPath(fromPath), to = splitPath(toPath);
  if (!from || !to) throw ActionError("link ends must be of the form processor.property");
  try {
    doc_.edited().addLink({{from->first, from->second}, {to->first, to->second}, bidirectional});
  } catch (const NetworkError& e) {
    throw ActionError(e.what());
  }
  doc_.markChanged();
  log_.info("linked " + fromPath + (bidirectional ? " <-> " : " -> ") + toPath);
}

void EditorActions::removeLink(const PropertyLink& link) {
  const auto& links = doc_.edited().links();
  if (std::find(links.begin(), links.end(), link) == links.end())
    throw ActionError("no link from " + link.from.toString() + " to " + link.to.toString());
  doc_.edited().removeLink(link);
  doc_.markChanged();
  log_.info("unlinked " + link.from.toString() + " and " + link.to.toString());
}

void EditorActions::setProperty(const std::string& path, const std::string& text) {
  Property& prop = property(path);
  if (prop.isDerived()) throw ActionError(path + " is derived (computed by its processor) and cannot be set");
  if (auto err = prop.setFromString(text)) throw ActionError(path + ": " + *err);
  doc_.markChanged();
}

void EditorActions::setPropertyJson(const std::string& path, const nlohmann::json& value) {
  Property& prop = property(path);
  if (prop.isDerived()) throw ActionError(path + " is derived (computed by its processor) and cannot be set");
  if (auto err = prop.fromJson(value)) throw ActionError(path + ": " + *err);
  doc_.markChanged();
}

void EditorActions::resetProperty(const std::string& path) {
  property(path).resetToDefault();
  doc_.markChanged();
}

void EditorActions::moveProcessor(const std::string& id, glm::vec2 position) {
  Processor& p = processor(id);
  if (!p.editorData().is_object()) p.editorData() = nlohmann::json::object();
  p.editorData()["x"] = coordinate(position.x);
  p.editorData()["y"] = coordinate(position.y);
  doc_.markChanged();
}

void EditorActions::loadPlugin(const std::filesystem::path& file) {
  if (isCompositeFile(file)) {
    try {
      registerCompositeFile(setup_.registry, file);
    } catch (const std::runtime_error& e) {
      throw ActionError(e.what());
    }
    log_.info("registered the composite type of " + file.string());
    replacePlaceholders();
    return;
  }
  const auto before = setup_.registry.all().size();
  try {
    setup_.plugins.load(file, setup_.modules);
  } catch (const PluginError& e) {
    throw ActionError(e.what());
  }
  for (const auto& conflict : setup_.plugins.records().back().conflicts) log_.warning(conflict);
  const auto& plugin = setup_.modules.modules().back();
  log_.info("loaded plugin '" + plugin.name + "' from " + file.string() + ": " +
            std::to_string(setup_.registry.all().size() - before) + " processor type(s)");
  replacePlaceholders();
}

void EditorActions::replacePlaceholders() {
  const SerializeContext ctx{doc_.path().empty() ? std::filesystem::current_path() : doc_.path().parent_path()};
  std::size_t missing = 0;
  for (const auto& p : doc_.network().processors()) missing += dynamic_cast<const MissingProcessor*>(p.get()) != nullptr;
  if (missing == 0) return;
  for (const auto& problem : voxflow::replacePlaceholders(doc_.network(), setup_.registry, ctx))
    log_.error(problem.toString());
  std::size_t left = 0;
  for (const auto& p : doc_.network().processors()) left += dynamic_cast<const MissingProcessor*>(p.get()) != nullptr;
  if (left < missing) {
    log_.info(std::to_string(missing - left) + " placeholder(s) became real processors");
    doc_.markChanged();
  }
}

std::string EditorActions::group(const std::vector<std::string>& ids, const std::string& compositeId) {
  try {
    Composite& c = groupIntoComposite(doc_.edited(), ids, compositeId);
    doc_.markChanged();
    log_.info("grouped " + std::to_string(ids.size()) + " processor(s) into " + c.id());
    return c.id();
  } catch (const NetworkError& e) {
    throw ActionError(e.what());
  }
}

std::vector<std::string> EditorActions::ungroup(const std::string& id) {
  try {
    auto ids = ungroupComposite(doc_.edited(), id);
    doc_.markChanged();
    std::string names;
    for (const auto& i : ids) names += (names.empty() ? "" : ", ") + i;
    log_.info("ungrouped " + id + " into " + std::to_string(ids.size()) + " processor(s): " + names);
    return ids;
  } catch (const NetworkError& e) {
    throw ActionError(e.what());
  }
}

void EditorActions::saveComposite(const std::string& id, const std::string& type, const std::filesystem::path& file) {
  auto* c = dynamic_cast<Composite*>(&processor(id));
  if (!c) throw ActionError(id + " is not a Composite (group processors first)");
  if (setup_.registry.find(type)) throw ActionError("a processor type '" + type + "' exists already");
  try {
    saveCompositeFile(*c, {type, type, "made in the editor from " + id}, setup_.registry, file);
    registerCompositeFile(setup_.registry, file);
  } catch (const std::runtime_error& e) {
    throw ActionError(e.what());
  }
  log_.info("saved composite type " + type + " to " + file.string());
}

void EditorActions::setTimeTarget(const std::string& path) {
  // Time belongs to the workspace's network, wherever the editor is.
  Network& net = doc_.network();
  std::vector<PropertyPath> targets;
  if (!path.empty()) {
    Property* p = net.findProperty(path);
    if (!p) throw ActionError("no property '" + path + "' in the workspace's network");
    if (p->typeName() != "int") throw ActionError("'" + path + "' is not an int property, so it cannot drive time");
    auto parts = splitPath(path);
    targets.push_back({parts->first, parts->second});
  }
  net.setTimeTargets(std::move(targets));
  doc_.markChanged();
}

void EditorActions::setTime(int step) {
  try {
    doc_.network().setTime(step);
  } catch (const NetworkError& e) {
    throw ActionError(e.what());
  }
  doc_.markChanged();
}

int EditorActions::loadPluginFolder(const std::filesystem::path& dir) {
  const auto before = setup_.modules.modules().size();
  for (const auto& err : setup_.plugins.loadDirectory(dir, setup_.modules)) log_.error(err);
  const int added = static_cast<int>(setup_.modules.modules().size() - before);
  log_.info("loaded " + std::to_string(added) + " plugin(s) from " + dir.string());
  return added;
}

}  // namespace voxflow::editor
