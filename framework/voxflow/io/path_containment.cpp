#include "voxflow/io/path_containment.h"

namespace voxflow::io {

std::filesystem::path resolvedPath(const std::filesystem::path& p) {
  std::error_code ec;
  auto abs = std::filesystem::absolute(p, ec);
  if (ec) abs = p;
  auto canon = std::filesystem::weakly_canonical(abs, ec);
  return (ec ? abs : canon).lexically_normal();
}

bool isInsideFolder(const std::filesystem::path& file, const std::filesystem::path& folder) {
  const auto rel = file.lexically_relative(folder);
  return !rel.empty() && rel != "." && *rel.begin() != "..";
}

}  // namespace voxflow::io
