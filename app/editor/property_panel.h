#pragma once
// The property panel: one widget per property type of the selected
// processor, drawn by visiting its properties (voxflow::PropertyVisitor), so
// a new property type does not compile until it has a widget here.
//
//   bool -> checkbox; int/float -> slider over the range (drag field for
//   huge ranges); ivec/vec -> drag fields; option -> combo; string -> text;
//   path -> text + file picker; color -> colour picker; camera -> its
//   numbers and Reset; transfer_function -> TransferFunctionEditor;
//   plugin types -> their JSON, edited through fromJson.
//
// Right-click a label to reset the property to its default. A property
// differing from its default is drawn brighter; a linked one says so.
#include <map>
#include <string>

#include "document.h"
#include "file_dialog.h"
#include "histogram.h"
#include "transfer_function_editor.h"
#include "voxflow/workspace/output_policy.h"
#include "voxflow/plugin/property_widget_registry.h"
#include "voxflow/properties/property_visitor.h"

namespace voxflow::editor {

class PropertyPanel : public PropertyVisitor {
 public:
  // A file chosen in a dialog joins `outputs`: the user gave that path.
  // `widgets`: the modules' widgets for property types the panel does not know.
  PropertyPanel(Document& document, FileDialog& files, OutputPolicy& outputs, const PropertyWidgetRegistry& widgets)
      : doc_(document), files_(files), outputs_(outputs), widgets_(widgets) {}

  // Draws the properties of `processor` (null: a hint) into the current window.
  void draw(Processor* processor);

  void visit(BoolProperty&) override;
  void visit(NumericProperty<int>&) override;
  void visit(NumericProperty<float>&) override;
  void visit(NumericProperty<glm::ivec2>&) override;
  void visit(NumericProperty<glm::ivec3>&) override;
  void visit(NumericProperty<glm::vec2>&) override;
  void visit(NumericProperty<glm::vec3>&) override;
  void visit(NumericProperty<glm::vec4>&) override;
  void visit(OptionProperty&) override;
  void visit(StringProperty&) override;
  void visit(FilePathProperty&) override;
  void visit(ColorProperty&) override;
  void visit(CameraProperty&) override;
  void visit(TransferFunctionProperty&) override;
  void visitOther(Property&) override;

 private:
  void label(Property& p);
  void changed() { doc_.markChanged(); }
  // A text field that applies its text when Enter is pressed or it loses focus.
  bool textField(const std::string& current, std::string& out);
  std::shared_ptr<const Volume> inputVolume(const Processor& p) const;

  Document& doc_;
  FileDialog& files_;
  OutputPolicy& outputs_;
  const PropertyWidgetRegistry& widgets_;
  TransferFunctionEditor tfEditor_;
  HistogramCache histogram_;
  std::map<std::string, std::string> textBuffers_;
  Processor* current_ = nullptr;
};

}  // namespace voxflow::editor
