#pragma once
// A transfer function (the transfer function editor in the editor). JSON: an
// array of {"pos", "color"} keys, or a preset name ("ct-bone").
#include <optional>
#include <string>

#include "voxflow/properties/transfer_function.h"
#include "voxflow/properties/value_property.h"

namespace voxflow {

class TransferFunctionProperty : public ValueProperty<TransferFunction> {
 public:
  using ValueProperty<TransferFunction>::ValueProperty;
  std::string_view typeName() const override { return "transfer_function"; }
  void accept(PropertyVisitor& v) override;
  nlohmann::json describe() const override;

  // A normalised data value that the editor marks on the histogram under
  // the function, with what it is ("automatic threshold (Otsu)"): set by
  // the processor when it sees its data, as NumericProperty::setDataRange.
  // Never saved; setting it changes and invalidates nothing.
  void setMark(float value, std::string what) {
    mark_ = value;
    markLabel_ = std::move(what);
  }
  void clearMark() { mark_.reset(); }
  std::optional<float> mark() const { return mark_; }
  const std::string& markLabel() const { return markLabel_; }

  // The channel of a multi-channel volume this function classifies (the
  // MultiChannelRayCaster's transfer_function_c is channel c), over that
  // channel's own range: the editor draws that channel's histogram under
  // it. 0 for the functions of one-channel renderers. Declared with the
  // property, never saved.
  void setChannel(int channel) { channel_ = channel; }
  int channel() const { return channel_; }

 protected:
  nlohmann::json valueToJson(const TransferFunction& v, const SerializeContext&) const override { return v; }
  std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                           TransferFunction& out) const override;

 private:
  std::optional<float> mark_;
  std::string markLabel_;
  int channel_ = 0;
};

}  // namespace voxflow
