#include "voxflow/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

namespace voxflow {
namespace {

std::filesystem::path temporarySibling(const std::filesystem::path& path) {
  std::random_device rd;
  auto name = "." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
              std::to_string(rd());
  return path.parent_path() / name;
}

// The file a save of `path` replaces: symbolic links followed (a relative
// link is relative to its own folder), so that saving through a link
// updates its target and keeps the link. A dangling link's target is created.
std::filesystem::path followLinks(std::filesystem::path path) {
  for (int hops = 0; hops < 40; ++hops) {  // 40: the kernel's own limit (ELOOP)
    std::error_code ec;
    if (!std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec)) || ec) return path;
    const auto target = std::filesystem::read_symlink(path, ec);
    if (ec) return path;
    path = target.is_absolute() ? target : path.parent_path() / target;
  }
  throw std::runtime_error("too many levels of symbolic links");
}

std::string errnoText() { return std::strerror(errno); }

// Flushes a file or a folder to the disk. A file system that cannot sync a
// folder (EINVAL) is not an error: there is nothing more to be had.
void syncToDisk(const std::filesystem::path& path, bool folder) {
  const int fd = ::open(path.c_str(), (folder ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open '" + path.string() + "' to flush it: " + errnoText());
  const bool ok = ::fsync(fd) == 0 || (folder && (errno == EINVAL || errno == EROFS));
  const std::string why = ok ? "" : errnoText();
  ::close(fd);
  if (!ok) throw std::runtime_error("cannot flush '" + path.string() + "' to the disk: " + why);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& requested,
                         const std::function<void(std::ostream&)>& write) {
  std::filesystem::path path;
  try {
    path = followLinks(requested);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("saving '") + requested.string() + "' failed: " + e.what());
  }
  // The replaced file's permissions (and owner, where we may) carry over:
  // a save must not make a private file world-readable, or drop a group.
  std::optional<struct stat> previous;
  if (struct stat st {}; ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) previous = st;
  const auto tmp = temporarySibling(path);
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot create '" + tmp.string() + "'");
      write(out);
      out.flush();
      if (!out) throw std::runtime_error("writing '" + tmp.string() + "' failed (disk full?)");
    }
    if (previous) {
      if (::chmod(tmp.c_str(), previous->st_mode & 07777) != 0)
        throw std::runtime_error("cannot give '" + tmp.string() + "' the mode of the file it replaces: " + errnoText());
      // Only root may give a file away; keeping the group works for members.
      // Neither failing is a reason to refuse the save.
      if (::chown(tmp.c_str(), previous->st_uid, previous->st_gid) != 0)
        (void)!::chown(tmp.c_str(), static_cast<uid_t>(-1), previous->st_gid);
    }
    // Durable, not only atomic: the data reaches the disk before the rename
    // makes it the file, and the rename itself reaches it with the folder.
    // Without both, a power cut could leave an empty file where the old one was.
    syncToDisk(tmp, false);
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot replace '" + path.string() + "': " + ec.message());
  } catch (const std::runtime_error& e) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error(std::string("saving '") + requested.string() + "' failed: " + e.what());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  try {
    syncToDisk(path.parent_path().empty() ? "." : path.parent_path(), true);
  } catch (const std::runtime_error& e) {
    // The new file is in place; only its durability is in doubt. Say so.
    throw std::runtime_error(std::string("saved '") + requested.string() + "', but " + e.what());
  }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  writeFileAtomically(path, [&](std::ostream& out) { out.write(content.data(), content.size()); });
}

}  // namespace voxflow
