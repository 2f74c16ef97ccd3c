#include "voxflow/io/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace voxflow {
namespace {

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not an ordinary file";
}

std::string megabytes(std::size_t bytes) {
  return std::to_string((bytes + (std::size_t(1) << 20) - 1) >> 20) + " MiB";
}

std::optional<std::string> checkStat(const struct stat& st, std::size_t maxBytes) {
  if (!S_ISREG(st.st_mode)) return "not a regular file (" + kindOf(st.st_mode) + ")";
  if (static_cast<std::size_t>(st.st_size) > maxBytes)
    return "too large: " + megabytes(static_cast<std::size_t>(st.st_size)) + ", the limit is " + megabytes(maxBytes);
  return std::nullopt;
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::optional<std::string> whyNotRegularFile(const std::filesystem::path& file, std::size_t maxBytes) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return std::string(errno == ENOENT ? "no such file" : std::strerror(errno));
  return checkStat(st, maxBytes);
}

std::string readRegularFile(const std::filesystem::path& file, const std::string& what, std::size_t maxBytes) {
  auto fail = [&](const std::string& why) { return FileReadError(file, what, why); };
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
  Descriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) throw fail(errno == ENOENT ? "no such file" : std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw fail(std::strerror(errno));
  if (auto why = checkStat(st, maxBytes)) throw fail(*why);
  std::string data;
  data.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  // Reads until end of file, up to one byte past the limit: a file that
  // grows while being read is still bounded.
  while (true) {
    if (got == data.size()) {
      if (data.size() > maxBytes) throw fail("too large: it grew past the limit of " + megabytes(maxBytes));
      data.resize(std::min(maxBytes + 1, std::max<std::size_t>(data.size() * 2, 4096)));
    }
    const ssize_t n = ::read(fd.get(), data.data() + got, data.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw fail(std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  data.resize(got);
  return data;
}

}  // namespace voxflow
