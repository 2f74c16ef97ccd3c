#pragma once
// The property panel: one widget per property type of the selected
// processor, drawn by visiting its properties (voxflow::PropertyVisitor), so
// a new property type does not compile until it has a widget here.
//
//   bool -> checkbox; int/float -> slider over the range (drag field for
//   huge ranges); ivec/vec -> drag fields; option -> combo; string -> text;
//   path -> text + file picker; color -> colour picker; camera -> its
//   numbers and Reset; transfer_function -> TransferFunctionEditor;
//   label_settings -> LabelSettingsWidget (a row per label of the input);
//   plugin types -> their JSON, edited through fromJson.
//
// Right-click a label to reset the property to its default. A property
// differing from its default is drawn brighter; a linked one says so under
// its name. Labels wrap in a column that is a share of the panel's width
// (the user sets the width with the splitter); one that needs more than two
// lines ends in "..." and the tooltip has it whole. Only properties that
// apply are shown (Property::isVisible); a line says how many do not.
// The status, its progress bar and Cancel have a fixed place at the top,
// drawn whether or not work is under way, so no widget moves when it starts.
// Choosing a file (text field or picker) goes through
// FilePathProperty::choose, which selects the source that reads it, and is
// logged. A composite's properties are grouped by the inner processor.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "document.h"
#include "file_dialog.h"
#include "histogram.h"
#include "label_settings_widget.h"
#include "log.h"
#include "transfer_function_editor.h"
#include "voxflow/workspace/output_policy.h"
#include "voxflow/plugin/property_widget_registry.h"
#include "voxflow/properties/property_visitor.h"

namespace voxflow::editor {

class PropertyPanel : public PropertyVisitor {
 public:
  // A file chosen in a dialog joins `outputs`: the user gave that path.
  // `widgets`: the modules' widgets for property types the panel does not know.
  PropertyPanel(Document& document, FileDialog& files, OutputPolicy& outputs, Log& log,
                const PropertyWidgetRegistry& widgets)
      : doc_(document), files_(files), outputs_(outputs), log_(log), widgets_(widgets) {}

  // Draws the properties of `processor` (null: a hint) into the current window.
  void draw(Processor* processor);
  // The labels of the last frame that did not fit their column whole
  // ("PROC.PROP"): the `expect-labels-whole` script step checks it.
  const std::vector<std::string>& cutLabels() const { return cutLabels_; }
  // What choosing a file in the field or the picker does: sets the path,
  // selects the source that reads it (FilePathProperty::choose), logs both.
  void choose(FilePathProperty& p, const std::filesystem::path& file);
  // What a label's "Key" menu entry does with "PROC.PROP" (the timeline keys it).
  void setKeyAction(std::function<void(const std::string&)> action) { keyAction_ = std::move(action); }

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
  void visit(LabelSettingsProperty&) override;
  void visitOther(Property&) override;

 private:
  void label(Property& p);
  // A name wrapped into the label column (two lines at most); true when cut.
  bool labelText(const std::string& text, float width);
  // A button at the right end of the current row (Reset of a camera or a
  // transfer function), clear of the label.
  bool rightButton(const char* text);
  void drawStatus(Processor& p);
  std::function<void(const std::string&)> keyAction_;
  void changed() { doc_.markChanged(); }
  // A text field that applies its text when Enter is pressed or it loses focus.
  bool textField(const std::string& current, std::string& out);
  std::shared_ptr<const Volume> inputVolume(const Processor& p) const;

  Document& doc_;
  FileDialog& files_;
  OutputPolicy& outputs_;
  Log& log_;
  float labelWidth_ = 150.0f;
  std::vector<std::string> cutLabels_;
  const PropertyWidgetRegistry& widgets_;
  TransferFunctionEditor tfEditor_;
  LabelSettingsWidget labelSettings_;
  HistogramCache histogram_;
  std::map<std::string, std::string> textBuffers_;
  Processor* current_ = nullptr;
};

}  // namespace voxflow::editor
