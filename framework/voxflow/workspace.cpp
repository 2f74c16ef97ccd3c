#include "voxflow/workspace.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "voxflow/atomic_file.h"
#include "voxflow/json_parse.h"
#include "voxflow/regular_file.h"
#include "voxflow/processor_registry.h"

namespace voxflow {
namespace {

using json = nlohmann::json;

// Collects problems with their place in the document.
class Problems {
 public:
  explicit Problems(std::vector<Problem>& out) : out_(out) {}
  void add(std::string where, std::string what) { out_.push_back({std::move(where), std::move(what)}); }

 private:
  std::vector<Problem>& out_;
};

std::string at(std::string_view pointer, std::string_view context) {
  std::string s(pointer);
  if (!context.empty()) s += " (" + std::string(context) + ")";
  return s;
}

std::string processorContext(const std::string& id) { return "processor '" + id + "'"; }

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
    if (auto err = p->fromJson(value, ctx)) problems.add(where, *err);
  }
}

void loadProcessors(const json& list, Network& net, const ProcessorRegistry& registry, const SerializeContext& ctx,
                    Problems& problems) {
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
    auto proc = registry.create(typeText);
    if (!proc) {
      std::string hint;
      if (entry.contains("plugin") && entry["plugin"].is_string())
        hint = "it was saved from plugin '" + entry["plugin"].get<std::string>() + "'; ";
      problems.add(at(pointer + "/type", processorContext(idText)),
                   "unknown processor type '" + typeText + "' (" + hint +
                       "is the plugin that provides it loaded? use --plugin FILE or VOXFLOW_PLUGIN_PATH)");
      continue;
    }
    Processor* added = nullptr;
    try {
      added = &net.add(std::move(proc), idText);
    } catch (const NetworkError& e) {
      problems.add(at(pointer + "/id", processorContext(idText)), e.what());
      continue;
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
  static const std::vector<WorkspaceMigration> migrations;  // immutable table, not state
  return migrations;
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

LoadedWorkspace workspaceFromJson(const json& input, const ProcessorRegistry& registry, const SerializeContext& ctx) {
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
  if (auto v = input.find("version"); v == input.end() || !v->is_number_integer() || *v != kWorkspaceVersion) {
    migrated = input;
    const auto before = result.problems.size();
    migrateWorkspace(migrated, workspaceMigrations(), result.problems);
    if (result.problems.size() != before) return result;
    ws = &migrated;
  }
  for (const auto& [key, value] : ws->items()) {
    if (key != "format" && key != "version" && key != "processors" && key != "connections" && key != "links")
      problems.add("/" + key, "unknown section '" + key + "' (known: format, version, processors, connections, links)");
  }
  // A section by reference (json::value() would copy it), [] when absent.
  auto section = [&](const char* key) -> const json& {
    static const json kAbsent = json::array();  // immutable, not state
    auto it = ws->find(key);
    return it == ws->end() ? kAbsent : *it;
  };
  loadProcessors(section("processors"), *result.network, registry, ctx, problems);
  loadConnections(section("connections"), *result.network, problems);
  loadLinks(section("links"), *result.network, problems);
  return result;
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
  return workspaceFromJson(parsed, registry, ctx);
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

nlohmann::ordered_json workspaceToJson(const Network& net, const ProcessorRegistry& registry,
                                       const SerializeContext& ctx) {
  using ojson = nlohmann::ordered_json;
  ojson ws;
  ws["format"] = kWorkspaceFormat;
  ws["version"] = kWorkspaceVersion;
  ws["processors"] = ojson::array();
  for (const auto& p : net.processors()) {
    ojson entry;
    entry["id"] = p->id();
    entry["type"] = p->info().type;
    if (auto* reg = registry.find(p->info().type); reg && reg->origin != "standard") entry["plugin"] = reg->origin;
    ojson props = ojson::object();
    for (auto* prop : p->properties())
      if (!prop->isDefault()) props[prop->id()] = ojson::parse(prop->toJson(ctx).dump());
    if (!props.empty()) entry["properties"] = std::move(props);
    if (!p->editorData().empty()) entry["editor"] = ojson::parse(p->editorData().dump());
    ws["processors"].push_back(std::move(entry));
  }
  ws["connections"] = ojson::array();
  for (const auto& c : net.connections()) ws["connections"].push_back({c.from->path(), c.to->path()});
  ws["links"] = ojson::array();
  for (const auto& l : net.links()) {
    ojson link;
    link["from"] = l.from.toString();
    link["to"] = l.to.toString();
    if (l.bidirectional) link["both"] = true;
    ws["links"].push_back(std::move(link));
  }
  return ws;
}

std::string workspaceToText(const Network& net, const ProcessorRegistry& registry, const SerializeContext& ctx) {
  return workspaceToJson(net, registry, ctx).dump(2) + "\n";
}

void saveWorkspace(const Network& net, const ProcessorRegistry& registry, const std::filesystem::path& file) {
  SerializeContext ctx{std::filesystem::absolute(file).parent_path()};
  writeFileAtomically(file, workspaceToText(net, registry, ctx));
}

}  // namespace voxflow
