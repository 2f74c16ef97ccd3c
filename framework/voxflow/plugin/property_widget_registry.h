#pragma once
// Editor widgets that modules bring for their own property types. The engine
// knows no GUI: a widget is a function the editor calls with its Dear ImGui
// context, for a property whose typeName() the editor's own widgets do not
// cover (PropertyVisitor::visitOther). A plugin that draws widgets links
// Dear ImGui itself and calls ImGui::SetCurrentContext(args.imguiContext)
// first, since its copy of the library has its own current-context pointer.
#include <functional>
#include <string>
#include <vector>

namespace voxflow {

class Property;

struct PropertyWidgetArgs {
  void* imguiContext = nullptr;  // ImGuiContext* of the editor
  float width = 0;               // the width the panel gives the widget, pixels
};
// Draws the widget; returns true when the user changed the property.
using PropertyWidget = std::function<bool(Property&, const PropertyWidgetArgs&)>;

class PropertyWidgetRegistry {
 public:
  struct Entry {
    std::string propertyType;
    PropertyWidget widget;
    std::string module;
  };
  // The first registration of a type wins; a second one returns false.
  bool add(std::string propertyType, PropertyWidget widget, std::string module);
  const Entry* find(std::string_view propertyType) const;
  const std::vector<Entry>& all() const { return entries_; }
  void removeModule(std::string_view module);

 private:
  std::vector<Entry> entries_;
};

}  // namespace voxflow
