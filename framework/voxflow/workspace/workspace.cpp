#include "voxflow/workspace/workspace.h"

#include <algorithm>
#include <map>
#include <set>
#include <fstream>
#include <sstream>

#include "voxflow/io/atomic_file.h"
#include "voxflow/io/json_parse.h"
#include "voxflow/io/regular_file.h"
#include "voxflow/composite/composite.h"
#include "voxflow/workspace/missing_processor.h"
#include "voxflow/plugin/processor_registry.h"

namespace voxflow {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

// Collects problems with their place in the document.
// Inside a composite, places are prefixed with where the composite is.
class Problems {
 public:
  explicit Problems(std::vector<Problem>& out, std::string prefix = {}) : out_(out), prefix_(std::move(prefix)) {}
  void add(std::string where, std::string what) { out_.push_back({prefix_ + where, std::move(what)}); }
  Problems nested(const std::string& pointer) const { return Problems(out_, prefix_ + pointer); }

 private:
  std::vector<Problem>& out_;
  std::string prefix_;
};

void loadCompositeDefinition(Composite& composite, const json& definition, const ProcessorRegistry& registry,
                             const SerializeContext& ctx, Problems problems);

std::string at(std::string_view pointer, std::string_view context) {
  std::string s(pointer);
  if (!context.empty()) s += " (" + std::string(context) + ")";
  return s;
}

std::string processorContext(const std::string& id) { return "processor '" + id + "'"; }

// A file the workspace names, relative to the workspace's folder where it
// has one (so the two can move together), and back.
std::string pathForJson(const std::filesystem::path& file, const SerializeContext& ctx) {
  if (ctx.baseDir.empty() || file.is_relative()) return file.generic_string();
  return file.lexically_relative(std::filesystem::absolute(ctx.baseDir)).generic_string();
}
std::string pathFromJson(const std::string& text, const SerializeContext& ctx) {
  const std::filesystem::path p(text);
  if (ctx.baseDir.empty() || p.is_absolute()) return p.generic_string();
  return (std::filesystem::absolute(ctx.baseDir) / p).lexically_normal().generic_string();
}

void loadProperties(Processor& proc, const json& props, const std::string& pointer, const SerializeContext& ctx,
                    Problems& problems) {
  if (!props.is_object()) {
    problems.add(at(pointer, processorContext(proc.id())), "\"properties\" must be an object, not " + jsonTypeName(props));
    return;
  }
  for (const auto& [key, value] : props.items()) {
    const std::string where = at(pointer + "/" + key, processorContext(proc.id()) + ", property '" + key + "'");
    Property* p = proc.property(key);
    if (!p) {
      std::string known;
      for (auto* q : proc.properties()) known += (known.empty() ? "" : ", ") + q->id();
      problems.add(where, proc.info().type + " has no property '" + key + "' (it has: " + known + ")");
      continue;
    }
    if (p->isDerived()) continue;  // computed by its processor; older workspaces saved it
    if (auto err = p->fromJson(value, ctx)) problems.add(where, *err);
  }
}

// `ordered` is the same list with its keys in the file's order (when the
// text is at hand), so a placeholder saves its entry back unchanged.
void loadProcessors(const json& list, const ojson* ordered, Network& net, const ProcessorRegistry& registry,
                    const SerializeContext& ctx, Problems& problems) {
  if (!list.is_array()) {
    problems.add("/processors", "must be an array of processors, not " + jsonTypeName(list));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& entry = list[i];
    const std::string pointer = "/processors/" + std::to_string(i);
    if (!entry.is_object()) {
      problems.add(pointer, "a processor must be an object with \"id\" and \"type\"");
      continue;
    }
    const auto idIt = entry.find("id"), typeIt = entry.find("type");
    if (idIt == entry.end() || typeIt == entry.end() || !idIt->is_string() || !typeIt->is_string()) {
      problems.add(pointer, "a processor needs a string \"id\" and a string \"type\"");
      continue;
    }
    const std::string idText = idIt->get<std::string>(), typeText = typeIt->get<std::string>();
    // A factory is a plugin's or a composite file's code: what it throws
    // is a problem of this processor, and the rest still loads.
    std::unique_ptr<Processor> proc;
    try {
      proc = registry.create(typeText);
    } catch (const std::exception& e) {
      problems.add(at(pointer + "/type", processorContext(idText)), "cannot make a '" + typeText + "': " + e.what());
      continue;
    }
    if (!proc) {
      std::string hint;
      if (entry.contains("plugin") && entry["plugin"].is_string())
        hint = "it was saved from plugin '" + entry["plugin"].get<std::string>() + "'; ";
      std::string how = "is the plugin that provides it loaded? use --plugin FILE or VOXFLOW_PLUGIN_PATH";
      if (entry.contains("python") && entry["python"].is_string())
        how = "it is a Python processor: run with --python " + pathFromJson(entry["python"].get<std::string>(), ctx);
      else if (hint.find("'python") != std::string::npos)
        how = "it is a Python processor: run with --python FILE.py, the file that registers it";
      problems.add(at(pointer + "/type", processorContext(idText)),
                   "unknown processor type '" + typeText + "' (" + hint + how +
                       "); kept as a placeholder, so saving loses nothing");
      const bool haveOrdered = ordered && ordered->is_array() && i < ordered->size();
      try {
        net.add(std::make_unique<MissingProcessor>(haveOrdered ? (*ordered)[i] : ojson::parse(entry.dump())), idText);
      } catch (const NetworkError& e) {
        problems.add(at(pointer + "/id", processorContext(idText)), e.what());
      }
      continue;
    }
    Processor* added = nullptr;
    try {
      added = &net.add(std::move(proc), idText);
    } catch (const NetworkError& e) {
      problems.add(at(pointer + "/id", processorContext(idText)), e.what());
      continue;
    }
    if (entry.contains("composite")) {
      auto* composite = dynamic_cast<Composite*>(added);
      if (composite && composite->savesInside())
        loadCompositeDefinition(*composite, entry["composite"], registry, ctx, problems.nested(pointer + "/composite"));
      else
        problems.add(at(pointer + "/composite", processorContext(idText)),
                     "only a processor of type Composite has a \"composite\" section");
    }
    if (entry.contains("properties")) loadProperties(*added, entry["properties"], pointer + "/properties", ctx, problems);
    if (entry.contains("editor")) added->editorData() = entry["editor"];
  }
}

void loadConnections(const json& list, Network& net, Problems& problems) {
  if (!list.is_array()) {
    problems.add("/connections", "must be an array of [\"processor.outport\", \"processor.inport\"] pairs");
    return;
  }
  // Resolved here one by one, then made together (Network::connectAll), so
  // that the cycle check is one pass however the list is ordered.
  std::vector<Connection> requests;
  std::vector<std::string> pointers;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& c = list[i];
    const std::string pointer = "/connections/" + std::to_string(i);
    if (!c.is_array() || c.size() != 2 || !c[0].is_string() || !c[1].is_string()) {
      problems.add(pointer, "a connection must be a pair [\"processor.outport\", \"processor.inport\"]");
      continue;
    }
    const std::string from = c[0].get<std::string>(), to = c[1].get<std::string>();
    Outport* out = net.findOutport(from);
    Inport* in = net.findInport(to);
    // A placeholder grows the ports its connections name, typed as the
    // other end (both ends missing: a type neither can check).
    auto placeholder = [&](const std::string& path) -> MissingProcessor* {
      auto parts = splitPath(path);
      return parts ? dynamic_cast<MissingProcessor*>(net.find(parts->first)) : nullptr;
    };
    if (auto* m = placeholder(from); m && !out) out = &m->outportFor(splitPath(from)->second, in);
    if (auto* m = placeholder(to); m && !in) in = &m->inportFor(splitPath(to)->second, out);
    auto describeMissing = [&](const std::string& path, bool outport) {
      auto parts = splitPath(path);
      if (!parts) return "'" + path + "' is not of the form processor.port";
      auto* p = net.find(parts->first);
      if (!p) return "no processor '" + parts->first + "' (for " + path + ")";
      std::string known;
      if (outport)
        for (auto* o : p->outports()) known += (known.empty() ? "" : ", ") + o->name();
      else
        for (auto* o : p->inports()) known += (known.empty() ? "" : ", ") + o->name();
      return p->info().type + " '" + p->id() + "' has no " + (outport ? "outport" : "inport") + " '" + parts->second +
             "' (it has: " + (known.empty() ? "none" : known) + ")";
    };
    if (!out) problems.add(pointer + "/0", describeMissing(from, true));
    if (!in) problems.add(pointer + "/1", describeMissing(to, false));
    if (!out || !in) continue;
    requests.push_back({out, in});
    pointers.push_back(pointer);
  }
  const auto refused = net.connectAll(requests);
  for (std::size_t i = 0; i < refused.size(); ++i)
    if (refused[i]) problems.add(pointers[i], *refused[i]);
}

void loadLinks(const json& list, Network& net, Problems& problems) {
  if (!list.is_array()) {
    problems.add("/links", "must be an array of {\"from\", \"to\", \"both\"} objects");
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& l = list[i];
    const std::string pointer = "/links/" + std::to_string(i);
    if (!l.is_object() || !l.value("from", json()).is_string() || !l.value("to", json()).is_string()) {
      problems.add(pointer, "a link needs \"from\" and \"to\" as \"processor.property\" strings");
      continue;
    }
    auto from = splitPath(l["from"].get<std::string>());
    auto to = splitPath(l["to"].get<std::string>());
    if (!from || !to) {
      problems.add(pointer, "link ends must be of the form processor.property");
      continue;
    }
    for (const auto& end : {*from, *to})
      if (auto* m = dynamic_cast<MissingProcessor*>(net.find(end.first))) m->propertyFor(end.second);
    const auto both = l.find("both");
    if (both != l.end() && !both->is_boolean()) {
      problems.add(pointer + "/both", "\"both\" must be true or false, not " + jsonTypeName(*both));
      continue;
    }
    try {
      net.addLink({{from->first, from->second}, {to->first, to->second}, both != l.end() && both->get<bool>()});
    } catch (const NetworkError& e) {
      problems.add(pointer, e.what());
    }
  }
}

// Line and column of a byte offset, for JSON syntax errors.
std::string lineColumn(std::string_view text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

const std::vector<WorkspaceMigration>& workspaceMigrations() {
  // What each format version changed in the engine's sections: nothing so
  // far. 1 -> 2 was a change of the perception module's processors (its
  // migration from version 0); 2 -> 3 added the "modules" section, which an
  // older file lacks (savedModuleVersion reads that as version 1).
  static const std::vector<WorkspaceMigration> migrations{{1, [](json&) {}}, {2, [](json&) {}}};  // a table, not state
  return migrations;
}

int savedModuleVersion(const json& ws, std::string_view module) {
  if (auto m = ws.find("modules"); m != ws.end() && m->is_object())
    if (auto v = m->find(module); v != m->end() && v->is_number_integer()) return v->get<int>();
  const json& format = ws.value("version", json());
  return format.is_number_integer() && format.get<std::int64_t>() <= 1 ? 0 : 1;
}

void migrateModules(json& ws, const ProcessorRegistry& registry, std::vector<Problem>& problems) {
  for (const auto& [name, module] : registry.moduleVersions()) {
    int version = savedModuleVersion(ws, name);
    if (version > module.version) {
      problems.push_back({"/modules/" + name, "saved with version " + std::to_string(version) + " of module '" +
                                                  name + "'; this program has version " +
                                                  std::to_string(module.version) + " (update the module)"});
      continue;
    }
    // A version step without a migration changed nothing that was saved.
    for (; version < module.version; ++version)
      for (const auto& m : module.migrations)
        if (m.fromVersion == version) m.upgrade(ws);
    if (version != savedModuleVersion(ws, name)) {
      if (!ws.contains("modules") || !ws["modules"].is_object()) ws["modules"] = json::object();
      ws["modules"][name] = version;
    }
  }
}

void migrateWorkspace(json& ws, const std::vector<WorkspaceMigration>& migrations, std::vector<Problem>& problems) {
  if (!ws.contains("version") || !ws["version"].is_number_integer()) {
    problems.push_back({"/version", "missing or not an integer (this program writes version " +
                                        std::to_string(kWorkspaceVersion) + ")"});
    return;
  }
  // Read without a wrap: 4294967297 is a version from the future, not 1.
  const json& v = ws["version"];
  if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(kWorkspaceVersion)
                             : v.get<std::int64_t>() > kWorkspaceVersion) {
    problems.push_back({"/version", "version " + v.dump() +
                                        " was written by a newer Voxflow; this one reads up to version " +
                                        std::to_string(kWorkspaceVersion)});
    return;
  }
  if (v.get<std::int64_t>() < 0) {
    problems.push_back({"/version", "version " + v.dump() + " is not a workspace version (negative)"});
    return;
  }
  int version = static_cast<int>(v.get<std::int64_t>());
  while (version < kWorkspaceVersion) {
    auto it = std::find_if(migrations.begin(), migrations.end(),
                           [&](const WorkspaceMigration& m) { return m.fromVersion == version; });
    if (it == migrations.end()) {
      problems.push_back({"/version", "no migration from version " + std::to_string(version)});
      return;
    }
    it->upgrade(ws);
    ws["version"] = ++version;
  }
}

namespace {

void loadCompositeDefinition(Composite& composite, const json& def, const ProcessorRegistry& registry,
                             const SerializeContext& ctx, Problems problems) {
  if (!def.is_object() || !def.value("network", json()).is_object()) {
    problems.add("", "a composite needs {\"network\": {...}, \"inports\", \"outports\", \"properties\"}");
    return;
  }
  const json& net = def["network"];
  Problems inside = problems.nested("/network");
  loadProcessors(net.value("processors", json::array()), nullptr, composite.inner(), registry, ctx, inside);
  loadConnections(net.value("connections", json::array()), composite.inner(), inside);
  loadLinks(net.value("links", json::array()), composite.inner(), inside);
  auto each = [&](const char* key, auto&& load) {
    const json list = def.value(key, json::array());
    if (!list.is_array()) return problems.add(std::string("/") + key, "must be an array");
    for (std::size_t i = 0; i < list.size(); ++i) {
      try {
        load(list[i]);
      } catch (const std::exception& e) {  // json type errors and NetworkError alike
        problems.add(std::string("/") + key + "/" + std::to_string(i), e.what());
      }
    }
  };
  each("inports", [&](const json& p) {
    composite.exposeInport(p.at("name").get<std::string>(), p.at("to").get<std::vector<std::string>>());
  });
  each("outports", [&](const json& p) {
    composite.exposeOutport(p.at("name").get<std::string>(), p.at("from").get<std::string>());
  });
  each("properties", [&](const json& p) { composite.exposeInnerProperty(p.get<std::string>()); });
}

void loadTime(const json& value, Network& net, Problems& problems) {
  std::vector<json> names;
  if (value.is_string()) names.push_back(value);
  else if (value.is_array()) names.assign(value.begin(), value.end());
  else {
    problems.add("/time", "must be \"processor.property\" or a list of them (the int properties that drive time)");
    return;
  }
  std::vector<PropertyPath> targets;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string pointer = value.is_array() ? "/time/" + std::to_string(i) : "/time";
    auto parts = names[i].is_string() ? splitPath(names[i].get<std::string>()) : std::nullopt;
    if (!parts) {
      problems.add(pointer, "a time target must be a \"processor.property\" string");
      continue;
    }
    const Property* p = net.findProperty(PropertyPath{parts->first, parts->second});
    if (!p) problems.add(pointer, "no property '" + names[i].get<std::string>() + "' to drive time");
    else if (p->typeName() != "int")
      problems.add(pointer, "'" + names[i].get<std::string>() + "' is a " + std::string(p->typeName()) +
                                " property; time is driven by int properties (time steps)");
    else targets.push_back({parts->first, parts->second});
  }
  net.setTimeTargets(std::move(targets));
}

LoadedWorkspace load(const json& input, const ojson* ordered, const ProcessorRegistry& registry,
                     const SerializeContext& ctx) {
  LoadedWorkspace result{std::make_unique<Network>(), {}};
  Problems problems(result.problems);
  if (!input.is_object()) {
    problems.add("", "a workspace must be a JSON object");
    return result;
  }
  if (auto format = input.find("format"); format == input.end() || *format != kWorkspaceFormat)
    problems.add("/format", std::string("expected \"") + kWorkspaceFormat + "\"; is this a Voxflow workspace?");
  // A current workspace is read in place; only an old one is copied to be
  // migrated. (Copying is recursive: no whole-document copy we can avoid.)
  const json* ws = &input;
  json migrated;
  bool modulesOutdated = false;
  for (const auto& [name, module] : registry.moduleVersions())
    modulesOutdated = modulesOutdated || savedModuleVersion(input, name) != module.version;
  const auto v = input.find("version");
  if (v == input.end() || !v->is_number_integer() || *v != kWorkspaceVersion || modulesOutdated) {
    migrated = input;
    const auto before = result.problems.size();
    migrateWorkspace(migrated, workspaceMigrations(), result.problems);
    if (result.problems.size() != before) return result;
    // The module versions depend on the format version the file had.
    migrated["version"] = *v;
    migrateModules(migrated, registry, result.problems);
    migrated["version"] = kWorkspaceVersion;
    if (result.problems.size() != before) return result;
    ws = &migrated;
  }
  for (const auto& [key, value] : ws->items()) {
    if (key != "format" && key != "version" && key != "processors" && key != "connections" && key != "links" &&
        key != "time" && key != "modules" && key != "editor" && key != "animation")
      problems.add("/" + key, "unknown section '" + key +
                                  "' (known: format, version, processors, connections, links, time, modules, editor, "
                                  "animation)");
  }
  // A section by reference (json::value() would copy it), [] when absent.
  auto section = [&](const char* key) -> const json& {
    static const json kAbsent = json::array();  // immutable, not state
    auto it = ws->find(key);
    return it == ws->end() ? kAbsent : *it;
  };
  const ojson* orderedProcessors =
      ordered && ordered->is_object() && ordered->contains("processors") ? &(*ordered)["processors"] : nullptr;
  loadProcessors(section("processors"), orderedProcessors, *result.network, registry, ctx, problems);
  // A placeholder keeps the version of its (unknown) module, to save it back.
  for (const auto& p : result.network->processors())
    if (auto* missing = dynamic_cast<MissingProcessor*>(p.get())) {
      const ojson entry = missing->entryToSave();
      if (entry.contains("plugin") && entry["plugin"].is_string())
        missing->setModuleVersion(savedModuleVersion(*ws, entry["plugin"].get<std::string>()));
    }
  loadConnections(section("connections"), *result.network, problems);
  loadLinks(section("links"), *result.network, problems);
  if (ws->contains("time")) loadTime((*ws)["time"], *result.network, problems);
  if (auto editor = ws->find("editor"); editor != ws->end()) {
    // The editor's own state (its layout): kept as it is, read only by the editor.
    if (editor->is_object()) result.network->editorData() = *editor;
    else problems.add("/editor", "must be an object, not " + jsonTypeName(*editor));
  }
  if (auto section = ws->find("animation"); section != ws->end()) {
    auto anim = animation::animationFromJson(*section, result.problems);
    animation::checkAnimation(anim, *result.network, result.problems);
    result.animation = std::move(anim);
  }
  return result;
}

}  // namespace

LoadedWorkspace workspaceFromJson(const json& input, const ProcessorRegistry& registry, const SerializeContext& ctx) {
  return load(input, nullptr, registry, ctx);
}

LoadedWorkspace workspaceFromText(std::string_view text, const ProcessorRegistry& registry, const SerializeContext& ctx) {
  json parsed;
  try {
    parsed = parseJson(text);  // depth-bounded (json_parse.h)
  } catch (const json::parse_error& e) {
    LoadedWorkspace result{std::make_unique<Network>(), {}};
    std::string what = e.what();
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line ...".
    if (auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    result.problems.push_back({lineColumn(text, e.byte > 0 ? e.byte - 1 : 0), "invalid JSON: " + what});
    return result;
  }
  // Again with the keys in the file's order, for placeholders to save back.
  const ojson ordered = ojson::parse(text, nullptr, /*allow_exceptions=*/false);
  return load(parsed, &ordered, registry, ctx);
}

LoadedWorkspace loadWorkspace(const std::filesystem::path& file, const ProcessorRegistry& registry) {
  // Only a regular file of bounded size (regular_file.h): a FIFO or
  // /dev/zero is refused with a message instead of blocking or filling memory.
  std::string text;
  try {
    text = readRegularFile(file, "workspace file");
  } catch (const FileReadError& e) {
    LoadedWorkspace result{std::make_unique<Network>(), {}};
    result.problems.push_back({file.string(), "cannot open the workspace file: " + e.reason()});
    return result;
  }
  SerializeContext ctx{std::filesystem::absolute(file).parent_path()};
  auto result = workspaceFromText(text, registry, ctx);
  for (auto& p : result.problems) p.where = file.filename().string() + (p.where.empty() ? "" : ":" + p.where);
  return result;
}

namespace {

bool isCompositeRelay(const Processor& p) {
  return p.info().type == "CompositeInput" || p.info().type == "CompositeOutput";
}

// The modules of the processor types written, with the versions to record.
using ModulesUsed = std::map<std::string, int, std::less<>>;
ojson compositeDefinitionToJson(const Composite& c, const ProcessorRegistry& registry, const SerializeContext& ctx,
                                ModulesUsed& used);

// processors, connections and links of `net`; the properties in `skip` (a
// composite's exposed ones, saved at its level) are left out. `used`
// collects the modules of the processor types written.
void networkToJson(const Network& net, const ProcessorRegistry& registry, const SerializeContext& ctx,
                   const std::vector<const Property*>& skip, ojson& out, ModulesUsed& used) {
  out["processors"] = ojson::array();
  for (const auto& p : net.processors()) {
    if (isCompositeRelay(*p)) continue;
    if (const auto* missing = dynamic_cast<const MissingProcessor*>(p.get())) {
      ojson entry = missing->entryToSave();
      if (entry.contains("plugin") && entry["plugin"].is_string())
        used.emplace(entry["plugin"].get<std::string>(), missing->moduleVersion());
      out["processors"].push_back(std::move(entry));
      continue;
    }
    ojson entry;
    entry["id"] = p->id();
    entry["type"] = p->info().type;
    if (auto* reg = registry.find(p->info().type); reg && !reg->origin.empty()) {
      if (auto v = registry.moduleVersions().find(reg->origin); v != registry.moduleVersions().end())
        used[reg->origin] = v->second.version;
      if (!reg->builtIn) entry["plugin"] = reg->origin;
      // A Python processor's file: what another process needs with --python.
      if (reg->origin.starts_with("python") && !reg->file.empty()) entry["python"] = pathForJson(reg->file, ctx);
    }
    if (const auto* c = dynamic_cast<const Composite*>(p.get()); c && c->savesInside())
      entry["composite"] = compositeDefinitionToJson(*c, registry, ctx, used);
    ojson props = ojson::object();
    for (auto* prop : p->properties())
      if (!prop->isDefault() && !prop->isDerived() && std::find(skip.begin(), skip.end(), prop) == skip.end())
        props[prop->id()] = ojson::parse(prop->toJson(ctx).dump());
    if (!props.empty()) entry["properties"] = std::move(props);
    if (!p->editorData().empty()) entry["editor"] = ojson::parse(p->editorData().dump());
    out["processors"].push_back(std::move(entry));
  }
  out["connections"] = ojson::array();
  for (const auto& c : net.connections())
    if (!isCompositeRelay(*c.from->owner()) && !isCompositeRelay(*c.to->owner()))
      out["connections"].push_back({c.from->path(), c.to->path()});
  out["links"] = ojson::array();
  for (const auto& l : net.links()) {
    ojson link;
    link["from"] = l.from.toString();
    link["to"] = l.to.toString();
    if (l.bidirectional) link["both"] = true;
    out["links"].push_back(std::move(link));
  }
}

ojson compositeDefinitionToJson(const Composite& c, const ProcessorRegistry& registry, const SerializeContext& ctx,
                                ModulesUsed& used) {
  ojson def;
  std::vector<const Property*> exposed;
  for (const auto& path : c.exposedPropertyPaths()) exposed.push_back(c.inner().findProperty(path));
  def["network"] = ojson::object();
  networkToJson(c.inner(), registry, ctx, exposed, def["network"], used);
  def["inports"] = ojson::array();
  for (const auto& e : c.exposedInports()) def["inports"].push_back({{"name", e.outer->name()}, {"to", e.targets}});
  def["outports"] = ojson::array();
  for (const auto& e : c.exposedOutports()) def["outports"].push_back({{"name", e.outer->name()}, {"from", e.source}});
  def["properties"] = c.exposedPropertyPaths();
  return def;
}

}  // namespace

nlohmann::ordered_json workspaceToJson(const Network& net, const ProcessorRegistry& registry,
                                       const SerializeContext& ctx, const animation::Animation* animation) {
  ojson ws;
  ws["format"] = kWorkspaceFormat;
  ws["version"] = kWorkspaceVersion;
  ModulesUsed used;
  networkToJson(net, registry, ctx, {}, ws, used);
  if (const auto& time = net.timeTargets(); time.size() == 1) {
    ws["time"] = time.front().toString();
  } else if (!time.empty()) {
    ws["time"] = ojson::array();
    for (const auto& t : time) ws["time"].push_back(t.toString());
  }
  for (const auto& [name, version] : used) ws["modules"][name] = version;
  if (!net.editorData().empty()) ws["editor"] = ojson::parse(net.editorData().dump());
  if (animation) ws["animation"] = animation::animationToJson(*animation);
  return ws;
}

std::string workspaceToText(const Network& net, const ProcessorRegistry& registry, const SerializeContext& ctx,
                            const animation::Animation* animation) {
  return workspaceToJson(net, registry, ctx, animation).dump(2) + "\n";
}

nlohmann::ordered_json compositeToJson(const Composite& composite, const ProcessorRegistry& registry,
                                       const SerializeContext& ctx) {
  ModulesUsed used;  // a composite file records no module versions
  return compositeDefinitionToJson(composite, registry, ctx, used);
}

std::vector<Problem> loadComposite(Composite& composite, const json& definition, const ProcessorRegistry& registry,
                                   const SerializeContext& ctx) {
  std::vector<Problem> result;
  loadCompositeDefinition(composite, definition, registry, ctx, Problems(result));
  return result;
}

std::vector<Problem> replacePlaceholders(Network& net, const ProcessorRegistry& registry, const SerializeContext& ctx) {
  std::vector<Problem> result;
  Problems problems(result);
  std::vector<std::string> ids;
  for (const auto& p : net.processors())
    if (auto* m = dynamic_cast<const MissingProcessor*>(p.get()); m && registry.find(m->missingType()))
      ids.push_back(p->id());
  for (const auto& id : ids) {
    const auto* missing = static_cast<const MissingProcessor*>(net.find(id));
    const ojson entry = missing->entryToSave();
    auto real = registry.create(missing->missingType());
    if (entry.contains("properties"))
      loadProperties(*real, json::parse(entry["properties"].dump()), "/" + id + "/properties", ctx, problems);
    if (entry.contains("editor")) real->editorData() = json::parse(entry["editor"].dump());
    for (auto& lost : net.replace(id, std::move(real))) problems.add(processorContext(id), lost);
  }
  return result;
}

void saveWorkspace(const Network& net, const ProcessorRegistry& registry, const std::filesystem::path& file,
                   const animation::Animation* animation) {
  SerializeContext ctx{std::filesystem::absolute(file).parent_path()};
  writeFileAtomically(file, workspaceToText(net, registry, ctx, animation));
}

}  // namespace voxflow
