#include "voxflow/io/referenced_file.h"

#include <cstdlib>
#include <stdexcept>

#include "voxflow/io/path_containment.h"

namespace voxflow::io {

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
  const auto target = resolvedPath(folder / named);
  if (!isInsideFolder(target, resolvedPath(folder.empty() ? std::filesystem::path(".") : folder)))
    throw refuse("leads outside the header's folder");
  return folder / named;
}

}  // namespace voxflow::io
