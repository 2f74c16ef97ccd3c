#include "voxflow/properties/option_property.h"

#include <algorithm>
#include <stdexcept>

#include "voxflow/properties/property_visitor.h"

namespace voxflow {

OptionProperty::OptionProperty(std::string id, std::string displayName, std::vector<Option> options,
                               std::string defaultId, InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(displayName), defaultId, level), options_(std::move(options)) {
  if (check(defaultId)) throw std::logic_error("OptionProperty '" + this->id() + "': default '" + defaultId +
                                               "' is not one of its options");
}

int OptionProperty::selectedIndex() const {
  for (std::size_t i = 0; i < options_.size(); ++i)
    if (options_[i].id == get()) return static_cast<int>(i);
  return -1;
}

nlohmann::json OptionProperty::describe() const {
  auto j = ValueProperty::describe();
  j["options"] = nlohmann::json::array();
  for (const auto& o : options_) j["options"].push_back({{"id", o.id}, {"label", o.label}});
  return j;
}

bool OptionProperty::canLinkTo(const Property& other) const {
  auto* o = dynamic_cast<const OptionProperty*>(&other);
  if (!o || o->options_.size() != options_.size()) return false;
  for (std::size_t i = 0; i < options_.size(); ++i)
    if (o->options_[i].id != options_[i].id) return false;
  return true;
}

std::optional<std::string> OptionProperty::valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                                         std::string& out) const {
  if (!j.is_string()) return "expected an option id (a string), got " + jsonTypeName(j);
  out = j.get<std::string>();
  return std::nullopt;
}

std::optional<std::string> OptionProperty::check(const std::string& v) const {
  for (const auto& o : options_)
    if (o.id == v) return std::nullopt;
  std::string list;
  for (const auto& o : options_) list += (list.empty() ? "" : ", ") + o.id;
  return "'" + v + "' is not an option (choose one of: " + list + ")";
}

Property::Visibility OptionProperty::isOneOf(std::vector<std::string> ids) const {
  for (const auto& id : ids)
    if (check(id)) throw std::logic_error("OptionProperty '" + this->id() + "': visibility names '" + id +
                                          "', which is not one of its options");
  std::string words = this->id() + " is ";
  for (std::size_t i = 0; i < ids.size(); ++i) words += (i == 0 ? "" : i + 1 == ids.size() ? " or " : ", ") + ids[i];
  return {[this, ids = std::move(ids)] { return std::find(ids.begin(), ids.end(), get()) != ids.end(); },
          std::move(words)};
}

std::string OptionProperty::constrain(std::string v) const { return check(v) ? get() : v; }

void OptionProperty::accept(PropertyVisitor& v) { v.visit(*this); }

}  // namespace voxflow
