#include "voxflow/io/referenced_file.h"

#include <cstdlib>
#include <stdexcept>

namespace voxflow::io {
namespace {

std::filesystem::path resolved(const std::filesystem::path& p) {
  std::error_code ec;
  auto canon = std::filesystem::weakly_canonical(p, ec);
  return (ec ? std::filesystem::absolute(p) : canon).lexically_normal();
}

bool inside(const std::filesystem::path& file, const std::filesystem::path& folder) {
  const auto rel = file.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

bool readingOutsideAllowed() {
  const char* env = std::getenv("VOXFLOW_READ_OUTSIDE");
  return env && std::string(env) == "1";
}

std::filesystem::path referencedFile(const std::filesystem::path& header, const std::string& name,
                                     const std::string& key) {
  const std::filesystem::path named(name);
  const std::filesystem::path folder = header.parent_path();
  if (readingOutsideAllowed()) return named.is_absolute() ? named : folder / named;
  const auto refuse = [&](const std::string& why) {
    return std::runtime_error(header.string() + ": " + key + " '" + name + "' " + why +
                              "; a header may name only files in its own folder or below "
                              "(set VOXFLOW_READ_OUTSIDE=1 to allow it)");
  };
  if (named.is_absolute()) throw refuse("is an absolute path");
  const auto target = resolved(folder / named);
  if (!inside(target, resolved(folder.empty() ? std::filesystem::path(".") : folder)))
    throw refuse("leads outside the header's folder");
  return folder / named;
}

}  // namespace voxflow::io
