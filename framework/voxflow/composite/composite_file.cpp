#include "voxflow/composite/composite_file.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "voxflow/io/atomic_file.h"
#include "voxflow/composite/composite.h"
#include "voxflow/io/json_parse.h"
#include "voxflow/io/regular_file.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow {
namespace {

using json = nlohmann::json;

// Composite types may hold instances of other composite types; 40 types
// that each hold two of the one before make 2^40 instances from a few kB.
// One budget for everything one instance makes, however deep, whatever path:
// the count starts when an instance is made from outside (a workspace, the
// editor, registration's check) and every instance made inside counts.
constexpr std::uint64_t kMaxCompositeInstances = 1000;
struct MakeBudget {
  int depth = 0;
  std::uint64_t made = 0;
};
thread_local MakeBudget makeBudget;

std::string problemsText(const std::vector<Problem>& problems) {
  std::string out;
  for (const auto& p : problems) out += "\n  " + p.toString();
  return out;
}

}  // namespace

bool isCompositeFile(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  const std::string suffix = ".composite.json";
  return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void saveCompositeFile(const Composite& composite, const CompositeTypeInfo& info, const ProcessorRegistry& registry,
                       const std::filesystem::path& file) {
  if (info.type.empty() || !std::all_of(info.type.begin(), info.type.end(), [](unsigned char c) { return std::isalnum(c); }))
    throw std::runtime_error("a composite type name is letters and digits ('" + info.type + "' is not)");
  const SerializeContext ctx{std::filesystem::absolute(file).parent_path()};
  nlohmann::ordered_json out;
  out["format"] = kCompositeFormat;
  out["version"] = 1;
  out["type"] = info.type;
  out["display_name"] = info.displayName.empty() ? info.type : info.displayName;
  out["category"] = "Composite";
  out["description"] = info.description;
  out["composite"] = compositeToJson(composite, registry, ctx);
  nlohmann::ordered_json props = nlohmann::ordered_json::object();
  for (const Property* p : composite.properties())
    if (!p->isDefault()) props[p->id()] = nlohmann::ordered_json::parse(p->toJson(ctx).dump());
  out["properties"] = std::move(props);
  writeFileAtomically(file, out.dump(2) + "\n");
}

void registerCompositeFile(ProcessorRegistry& registry, const std::filesystem::path& file) {
  // Read and parsed as every text from outside is (regular_file.h,
  // json_parse.h): a FIFO, /dev/zero or 100,000 nested arrays named
  // *.composite.json in a plugin folder is refused, not waited on or followed.
  const json doc = parseJsonOrDiscarded(readRegularFile(file, "composite file"));
  const std::string where = file.string() + ": ";
  if (doc.is_discarded() || !doc.is_object())
    throw std::runtime_error(where + "not valid JSON (or nested deeper than " + std::to_string(kMaxJsonDepth) +
                             " levels)");
  // A key of the wrong kind is a message naming it, not nlohmann's type_error.
  const auto text = [&](const char* key, const std::string& otherwise) {
    const auto it = doc.find(key);
    if (it == doc.end()) return otherwise;
    if (!it->is_string()) throw std::runtime_error(where + "\"" + key + "\" must be a string, not " + it->type_name());
    return it->get<std::string>();
  };
  if (doc.value("format", json()) != kCompositeFormat)
    throw std::runtime_error(where + "expected \"format\": \"" + kCompositeFormat + "\"");
  if (doc.value("version", json()) != 1) throw std::runtime_error(where + "only version 1 is known");
  const json type = doc.value("type", json());
  if (!type.is_string() || type.get<std::string>().empty()) throw std::runtime_error(where + "needs a \"type\" name");
  auto info = std::make_shared<ProcessorInfo>(ProcessorInfo{type.get<std::string>(),
                                                             text("display_name", type.get<std::string>()),
                                                             text("category", "Composite"), text("description", "")});
  const SerializeContext ctx{std::filesystem::absolute(file).parent_path()};
  const json definition = doc.value("composite", json());
  const json values = doc.value("properties", json::object());
  if (!values.is_object())
    throw std::runtime_error(where + "\"properties\" must be an object, not " + std::string(values.type_name()));
  // Everything is checked now, so that making one later cannot fail.
  auto make = [info, definition, values, ctx, &registry](std::vector<Problem>* problems) {
    struct Scope {
      Scope() {
        if (makeBudget.depth++ == 0) makeBudget.made = 0;
      }
      ~Scope() { --makeBudget.depth; }
    } scope;
    if (++makeBudget.made > kMaxCompositeInstances)
      throw std::runtime_error("composite type '" + info->type + "': making one makes more than " +
                               std::to_string(kMaxCompositeInstances) +
                               " composite instances (composite types that hold each other multiply)");
    auto c = std::make_unique<Composite>(*info);
    auto found = loadComposite(*c, definition, registry, ctx);
    if (values.is_object())
      for (const auto& [key, value] : values.items()) {
        Property* p = c->property(key);
        if (!p) found.push_back({"/properties/" + key, "the composite exposes no property '" + key + "'"});
        else if (auto err = p->fromJson(value, ctx)) found.push_back({"/properties/" + key, *err});
      }
    if (problems) *problems = std::move(found);
    return c;
  };
  std::vector<Problem> problems;
  make(&problems);
  if (!problems.empty()) throw std::runtime_error(where + "the composite does not load:" + problemsText(problems));
  // Listed as coming from its file, not as a standard processor. The
  // registry keeps the first registration of a type; say so here.
  const std::string previous = registry.origin();
  const std::filesystem::path previousFile = registry.originFile();
  registry.setOrigin("composite file", std::filesystem::absolute(file));
  const bool added = registry.add(*info, [info, make] { return make(nullptr); });
  registry.setOrigin(previous, previousFile);
  if (!added) throw std::runtime_error(where + registry.conflicts().back().message());
}

}  // namespace voxflow
