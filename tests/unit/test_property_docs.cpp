// Every property of a standard processor says what it does (issue 26:
// `voxflow processors`, the editor and Python's help() show the description
// and unit, so an undocumented property is a hole a newcomer falls into).
// The failures name `Type.property`, so the fix is obvious.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "standard_modules.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/plugin/processor_registry.h"

using namespace voxflow;

namespace {

// Calls f(type, property) for every property of every processor type the
// standard modules register (composites included: their exposed inner
// properties are theirs), and returns how many there were.
template <class F>
int forEachStandardProperty(F&& f) {
  ModuleRegistry modules;
  PluginLoader loader;
  registerStandardModules(loader, modules);
  int count = 0;
  for (const RegisteredProcessor* entry : modules.processors().all()) {
    const std::unique_ptr<Processor> processor = entry->create();
    if (!processor) {
      ADD_FAILURE() << entry->info->type << " could not be created";
      continue;
    }
    for (const Property* p : processor->properties()) {
      f(entry->info->type, *p);
      ++count;
    }
  }
  return count;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += "\n  " + n;
  return out;
}

}  // namespace

TEST(PropertyDocs, EveryStandardPropertyHasADescription) {
  std::vector<std::string> undocumented;
  const int count = forEachStandardProperty([&](const std::string& type, const Property& p) {
    if (p.description().empty()) undocumented.push_back(type + "." + p.id());
  });
  // The standard modules have well over a hundred properties: a registry
  // that registered nothing must not pass as "all documented".
  EXPECT_GT(count, 100);
  EXPECT_TRUE(undocumented.empty()) << undocumented.size() << " properties without a description:"
                                    << joined(undocumented);
}

// Units belong to numbers: a switch, a choice, a colour, a text or a file
// has none, and a unit there would be shown as if it meant something.
TEST(PropertyDocs, OnlyNumbersCarryUnits) {
  const std::set<std::string> unitless{"bool", "option", "color", "string", "path", "transfer_function"};
  std::vector<std::string> wrong;
  forEachStandardProperty([&](const std::string& type, const Property& p) {
    if (!p.unit().empty() && unitless.count(std::string(p.typeName())))
      wrong.push_back(type + "." + p.id() + " (" + std::string(p.typeName()) + ") has the unit '" + p.unit() + "'");
  });
  EXPECT_TRUE(wrong.empty()) << joined(wrong);
}

// Where the display name already names a unit ("Thickness (px)", "Crease
// (mm, 0 = off)"), the unit says the same, so the listing and the editor
// never disagree with the label beside them.
TEST(PropertyDocs, AUnitInTheDisplayNameIsTheUnit) {
  const std::map<std::string, std::string> spelled{{"px", "px"},   {"pixels", "px"},
                                                   {"mm", "mm"},   {"bytes", "bytes"},
                                                   {"samples per voxel", "samples per voxel"}};
  std::vector<std::string> wrong;
  int named = 0;
  forEachStandardProperty([&](const std::string& type, const Property& p) {
    const std::string& name = p.displayName();
    for (auto open = name.find('('); open != std::string::npos; open = name.find('(', open + 1)) {
      const auto close = name.find(')', open);
      if (close == std::string::npos) break;
      // The first item of the parentheses: "mm" of "(mm, 0 = off)".
      std::string first = name.substr(open + 1, close - open - 1);
      first = first.substr(0, first.find(','));
      const auto unit = spelled.find(first);
      if (unit == spelled.end()) continue;
      ++named;
      if (p.unit() != unit->second)
        wrong.push_back(type + "." + p.id() + ": display name '" + name + "', unit '" + p.unit() + "'");
    }
  });
  EXPECT_GT(named, 0);
  EXPECT_TRUE(wrong.empty()) << joined(wrong);
}
