#include "voxflow/properties/property.h"

#include <cmath>
#include <cstdlib>

#include "voxflow/io/json_parse.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

Property::Property(std::string id, std::string displayName, InvalidationLevel level)
    : id_(std::move(id)), displayName_(std::move(displayName)), level_(level) {}

void Property::notifyChanged() {
  modified_ = true;
  if (owner_) owner_->propertyChanged(*this);
}

std::optional<std::string> Property::setFromString(std::string_view text, const SerializeContext& ctx) {
  // Try the readings from most to least structured; report the first
  // reading's problem, which is usually the one the user meant.
  std::optional<std::string> firstError;
  auto attempt = [&](const nlohmann::json& value) {
    auto error = fromJson(value, ctx);
    if (error && !firstError) firstError = error;
    return !error;
  };
  // A number beyond double's range (1e400) is no JSON to nlohmann, and the
  // text reading then said "got a string": say what it is instead.
  if (!text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string_view::npos &&
      text.find_first_of("0123456789") != std::string_view::npos) {
    const std::string number(text);
    char* end = nullptr;
    const double v = std::strtod(number.c_str(), &end);
    if (end == number.c_str() + number.size() && !std::isfinite(v))
      return "'" + number + "' is a number beyond what a double holds (about 1.8e308)";
  }
  auto parsed = parseJsonOrDiscarded(text);  // depth-bounded (json_parse.h)
  if (!parsed.is_discarded() && attempt(parsed)) return std::nullopt;
  if (text.find(',') != std::string_view::npos) {
    auto list = parseJsonOrDiscarded("[" + std::string(text) + "]");
    if (!list.is_discarded() && attempt(list)) return std::nullopt;
  }
  if (attempt(nlohmann::json(std::string(text)))) return std::nullopt;
  return firstError;
}

nlohmann::json Property::describe() const {
  nlohmann::json j;
  j["id"] = id_;
  j["type"] = typeName();
  j["display_name"] = displayName_;
  j["default"] = defaultJson();
  if (!description_.empty()) j["description"] = description_;
  if (!unit_.empty()) j["unit"] = unit_;
  if (!visibility_.condition.empty()) j["shown_when"] = visibility_.condition;
  return j;
}

void Property::copyValueFrom(const Property& other) {
  if (!canLinkTo(other)) return;
  fromJson(other.toJson());
}

std::string jsonTypeName(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned: return "an integer";
    case nlohmann::json::value_t::number_float: return "a number";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::object: return "an object";
    default: return "something else";
  }
}

}  // namespace voxflow
