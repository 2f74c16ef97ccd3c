#pragma once
// The transfer function editor: keys as points (x = data value, y =
// opacity) over the histogram of the volume the processor gets (log-scaled
// bars), with the colour ramp underneath.
//
// Click on empty space adds a key (with the colour the function has there),
// drag a key to move it, right-click or Delete removes it, select one to pick
// its colour; the combo applies a preset. Every edit sets the property
// through TransferFunctionProperty::set.
#include <string>
#include <vector>

#include "voxflow/properties/transfer_function_property.h"

namespace voxflow::editor {

class TransferFunctionEditor {
 public:
  // Returns true when the property was changed this frame. `histogram` may be empty.
  bool draw(TransferFunctionProperty& property, const std::vector<float>& histogram);

 private:
  std::string propertyKey_;  // which property the selection belongs to
  int selected_ = -1;
  int dragging_ = -1;
};

}  // namespace voxflow::editor
