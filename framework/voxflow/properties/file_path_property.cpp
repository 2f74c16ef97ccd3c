#include "voxflow/properties/file_path_property.h"

#include <algorithm>
#include <stdexcept>

#include "voxflow/properties/option_property.h"
#include "voxflow/properties/property_visitor.h"

namespace voxflow {

nlohmann::json FilePathProperty::valueToJson(const std::filesystem::path& v, const SerializeContext& ctx) const {
  if (v.empty() || ctx.baseDir.empty() || v.is_relative()) return v.generic_string();
  return v.lexically_relative(std::filesystem::absolute(ctx.baseDir)).generic_string();
}

std::optional<std::string> FilePathProperty::valueFromJson(const nlohmann::json& j, const SerializeContext& ctx,
                                                           std::filesystem::path& out) const {
  if (!j.is_string()) return "expected a file path (a string), got " + jsonTypeName(j);
  std::filesystem::path p = j.get<std::string>();
  if (!p.empty() && p.is_relative() && !ctx.baseDir.empty())
    p = (std::filesystem::absolute(ctx.baseDir) / p).lexically_normal();
  out = p;
  return std::nullopt;
}

void FilePathProperty::selects(OptionProperty& option, std::vector<std::string> readers) {
  if (readers.empty()) throw std::logic_error("FilePathProperty '" + id() + "': selects() needs a reader option");
  option.isOneOf(readers);  // names only options it has (throws otherwise)
  selects_ = &option;
  readers_ = std::move(readers);
}

OptionProperty* FilePathProperty::choose(std::filesystem::path file) {
  set(std::move(file));
  if (!selects_ || get().empty()) return nullptr;
  if (std::find(readers_.begin(), readers_.end(), selects_->get()) != readers_.end()) return nullptr;
  selects_->set(readers_.front());
  return selects_;
}

void FilePathProperty::accept(PropertyVisitor& v) { v.visit(*this); }

}  // namespace voxflow
