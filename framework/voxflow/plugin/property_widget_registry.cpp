#include "voxflow/plugin/property_widget_registry.h"

#include <algorithm>

namespace voxflow {

bool PropertyWidgetRegistry::add(std::string propertyType, PropertyWidget widget, std::string module) {
  if (find(propertyType)) return false;
  entries_.push_back({std::move(propertyType), std::move(widget), std::move(module)});
  return true;
}

const PropertyWidgetRegistry::Entry* PropertyWidgetRegistry::find(std::string_view propertyType) const {
  auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.propertyType == propertyType; });
  return it == entries_.end() ? nullptr : &*it;
}

void PropertyWidgetRegistry::removeModule(std::string_view module) {
  std::erase_if(entries_, [&](const Entry& e) { return e.module == module; });
}

}  // namespace voxflow
