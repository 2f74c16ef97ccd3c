// voxflow processors: the registered processor types as JSON.
#include <iostream>

#include "cli.h"
#include "common/app_setup.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow processors [--plugin F]... [--python F.py]...

Prints a JSON array with one object per registered processor type:
  type, category, display_name, description, module and origin (the module that provides it; origin is its old name), file (its library; absent for built-in types),
  inports and outports (name, data type, optional/multi), and properties (id, type, default,
  plus range or options where they apply).
)";

// Bytes that are not UTF-8 (a plugin's Latin-1 description) become U+FFFD
// instead of an exception halfway through the output.
constexpr auto kReplaceBadUtf8 = nlohmann::json::error_handler_t::replace;

nlohmann::ordered_json describe(const RegisteredProcessor& entry) {
  auto proc = entry.create();
  nlohmann::ordered_json j;
  j["type"] = entry.info->type;
  j["category"] = entry.info->category;
  j["display_name"] = entry.info->displayName;
  j["description"] = entry.info->description;
  j["module"] = entry.origin;
  j["origin"] = entry.origin;
  if (!entry.file.empty()) j["file"] = entry.file.string();
  j["sink"] = entry.info->isSink;
  j["inports"] = nlohmann::ordered_json::array();
  for (auto* in : proc->inports()) {
    nlohmann::ordered_json p{{"name", in->name()}, {"data_type", in->dataType()}};
    if (in->isOptional()) p["optional"] = true;
    if (in->isMulti()) p["multi"] = true;
    if (!in->description().empty()) p["description"] = in->description();
    j["inports"].push_back(p);
  }
  j["outports"] = nlohmann::ordered_json::array();
  for (auto* out : proc->outports()) {
    nlohmann::ordered_json p{{"name", out->name()}, {"data_type", out->dataType()}};
    if (!out->description().empty()) p["description"] = out->description();
    j["outports"].push_back(p);
  }
  j["properties"] = nlohmann::ordered_json::array();
  for (auto* prop : proc->properties())
    j["properties"].push_back(nlohmann::ordered_json::parse(prop->describe().dump(-1, ' ', false, kReplaceBadUtf8)));
  return j;
}

}  // namespace

int processorsCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {"--plugin", "--python"});
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (!options.positional.empty()) throw UsageError("unexpected argument '" + options.positional.front() + "'");
  AppSetup setup;
  setUpApplication(setup, options.plugins);
  loadPythonFiles(setup, options.python);
  for (const auto& w : setup.warnings) std::cerr << "warning: " << w << "\n";
  auto list = nlohmann::ordered_json::array();
  for (const auto* entry : setup.registry.all()) {
    // A type whose factory fails is listed with why, and the rest still are.
    try {
      list.push_back(describe(*entry));
    } catch (const std::exception& e) {
      std::cerr << "warning: " << e.what() << "\n";
      list.push_back({{"type", entry->info->type}, {"origin", entry->origin}, {"error", e.what()}});
    }
  }
  // A plugin's strings may hold any bytes: the output stays valid JSON.
  std::cout << list.dump(2, ' ', false, kReplaceBadUtf8) << "\n";
  return kOk;
}

}  // namespace voxflow::cli
