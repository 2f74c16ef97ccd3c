#include "voxflow/atomic_file.h"

#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace voxflow {
namespace {

std::filesystem::path temporarySibling(const std::filesystem::path& path) {
  std::random_device rd;
  auto name = "." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
              std::to_string(rd());
  return path.parent_path() / name;
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write) {
  const auto tmp = temporarySibling(path);
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot create '" + tmp.string() + "'");
      write(out);
      out.flush();
      if (!out) throw std::runtime_error("writing '" + tmp.string() + "' failed (disk full?)");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot replace '" + path.string() + "': " + ec.message());
  } catch (const std::runtime_error& e) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error(std::string("saving '") + path.string() + "' failed: " + e.what());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  writeFileAtomically(path, [&](std::ostream& out) { out.write(content.data(), content.size()); });
}

}  // namespace voxflow
