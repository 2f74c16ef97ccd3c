#pragma once
// Double dispatch over the concrete property types: the editor's property
// panel is a PropertyVisitor that draws one widget per type, so a new
// property type is a compile error in every visitor until it gets a widget.
// Property types from plugins land in visitOther.
#include <glm/glm.hpp>

namespace voxflow {

class Property;
class BoolProperty;
template <class T> class NumericProperty;
class OptionProperty;
class StringProperty;
class FilePathProperty;
class ColorProperty;
class CameraProperty;
class TransferFunctionProperty;
class LabelSettingsProperty;

class PropertyVisitor {
 public:
  virtual ~PropertyVisitor() = default;
  virtual void visit(BoolProperty&) = 0;
  virtual void visit(NumericProperty<int>&) = 0;
  virtual void visit(NumericProperty<float>&) = 0;
  virtual void visit(NumericProperty<glm::ivec2>&) = 0;
  virtual void visit(NumericProperty<glm::ivec3>&) = 0;
  virtual void visit(NumericProperty<glm::vec2>&) = 0;
  virtual void visit(NumericProperty<glm::vec3>&) = 0;
  virtual void visit(NumericProperty<glm::vec4>&) = 0;
  virtual void visit(OptionProperty&) = 0;
  virtual void visit(StringProperty&) = 0;
  virtual void visit(FilePathProperty&) = 0;
  virtual void visit(ColorProperty&) = 0;
  virtual void visit(CameraProperty&) = 0;
  virtual void visit(TransferFunctionProperty&) = 0;
  virtual void visitOther(Property&) {}
  // Last, after visitOther, so that the slots before it keep their places
  // for plugins built before it was added (their properties call visitOther).
  virtual void visit(LabelSettingsProperty&) = 0;
};

}  // namespace voxflow
