#include "voxflow/properties/file_path_property.h"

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

void FilePathProperty::accept(PropertyVisitor& v) { v.visit(*this); }

}  // namespace voxflow
