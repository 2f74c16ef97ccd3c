#include "voxflow/composite/composite_file.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "voxflow/io/atomic_file.h"
#include "voxflow/composite/composite.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow {
namespace {

using json = nlohmann::json;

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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the composite file");
  std::stringstream text;
  text << in.rdbuf();
  const json doc = json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  const std::string where = file.string() + ": ";
  if (doc.is_discarded() || !doc.is_object()) throw std::runtime_error(where + "not valid JSON");
  if (doc.value("format", json()) != kCompositeFormat)
    throw std::runtime_error(where + "expected \"format\": \"" + kCompositeFormat + "\"");
  if (doc.value("version", json()) != 1) throw std::runtime_error(where + "only version 1 is known");
  const json type = doc.value("type", json());
  if (!type.is_string() || type.get<std::string>().empty()) throw std::runtime_error(where + "needs a \"type\" name");
  auto info = std::make_shared<ProcessorInfo>(ProcessorInfo{
      type.get<std::string>(), doc.value("display_name", type.get<std::string>()),
      doc.value("category", std::string("Composite")), doc.value("description", std::string())});
  const SerializeContext ctx{std::filesystem::absolute(file).parent_path()};
  const json definition = doc.value("composite", json());
  const json values = doc.value("properties", json::object());
  // Everything is checked now, so that making one later cannot fail.
  auto make = [info, definition, values, ctx, &registry](std::vector<Problem>* problems) {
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
  // The registry keeps the first registration of a type; say so here.
  if (!registry.add(*info, [info, make] { return make(nullptr); }))
    throw std::runtime_error(where + registry.conflicts().back().message());
}

}  // namespace voxflow
