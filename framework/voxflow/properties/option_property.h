#pragma once
// A choice among named options (a combo box in the editor). Workspaces store
// the option's stable id ("mip"), never its label ("Maximum intensity").
#include <vector>

#include "voxflow/properties/value_property.h"

namespace voxflow {

struct Option {
  std::string id;
  std::string label;
};

class OptionProperty : public ValueProperty<std::string> {
 public:
  // The default is the id of one of `options`.
  OptionProperty(std::string id, std::string displayName, std::vector<Option> options, std::string defaultId,
                 InvalidationLevel level = InvalidationLevel::InvalidOutput);

  const std::vector<Option>& options() const { return options_; }
  int selectedIndex() const;
  void select(int index) { set(options_.at(index).id); }
  bool is(std::string_view id) const { return get() == id; }
  // "Applies while this option is one of `ids`": the visibility rule of a
  // property that only matters for some choices (Property::showWhen).
  // `ids` must be ids of this property's options.
  Visibility isOneOf(std::vector<std::string> ids) const;

  std::string_view typeName() const override { return "option"; }
  nlohmann::json describe() const override;
  void accept(PropertyVisitor& v) override;
  bool canLinkTo(const Property& other) const override;

 protected:
  nlohmann::json valueToJson(const std::string& v, const SerializeContext&) const override { return v; }
  std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                           std::string& out) const override;
  std::optional<std::string> check(const std::string& v) const override;
  std::string constrain(std::string v) const override;

 private:
  std::vector<Option> options_;
};

}  // namespace voxflow
