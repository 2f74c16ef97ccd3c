#include "voxflow/io/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ext/stdio_filebuf.h>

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

std::string megabytes(std::uint64_t bytes) {
  return std::to_string((bytes + (std::size_t(1) << 20) - 1) >> 20) + " MiB";
}

std::optional<std::string> checkStat(const struct stat& st, std::uint64_t maxBytes) {
  if (!S_ISREG(st.st_mode)) return "not a regular file (" + kindOf(st.st_mode) + ")";
  if (static_cast<std::uint64_t>(st.st_size) > maxBytes)
    return "too large: " + megabytes(static_cast<std::uint64_t>(st.st_size)) + ", the limit is " + megabytes(maxBytes);
  return std::nullopt;
}

std::string openError(int error) { return error == ENOENT ? "no such file" : std::strerror(error); }

// Opens without blocking (a FIFO would otherwise wait for a writer) and
// checks the descriptor that was opened; throws FileReadError.
int openChecked(const std::filesystem::path& file, const std::string& what, std::uint64_t maxBytes,
                std::uint64_t& size) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw FileReadError(file, what, openError(errno));
  struct stat st {};
  std::optional<std::string> why;
  if (::fstat(fd, &st) != 0) why = std::strerror(errno);
  else why = checkStat(st, maxBytes);
  if (why) {
    ::close(fd);
    throw FileReadError(file, what, *why);
  }
  // Blocking again: for a regular file O_NONBLOCK means nothing, but a
  // descriptor handed on (gzdopen) should behave as an ordinary one.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  size = static_cast<std::uint64_t>(st.st_size);
  return fd;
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
  if (::stat(file.c_str(), &st) != 0) return openError(errno);
  return checkStat(st, maxBytes);
}

struct InputFile::Stream {
  explicit Stream(int fd) : buffer(fd, std::ios::in | std::ios::binary, 1 << 16), in(&buffer) {}
  __gnu_cxx::stdio_filebuf<char> buffer;  // owns the descriptor from here on
  std::istream in;
};

InputFile::InputFile(const std::filesystem::path& file, const std::string& what, std::uint64_t maxBytes)
    : path_(file) {
  // In the body: size_ is initialised after fd_, which would reset it to 0.
  fd_ = openChecked(file, what, maxBytes, size_);
}

InputFile::~InputFile() {
  if (!stream_ && fd_ >= 0) ::close(fd_);
}

std::istream& InputFile::stream() {
  if (!stream_) {
    if (fd_ < 0) throw std::logic_error("InputFile::stream after release");
    stream_ = std::make_unique<Stream>(fd_);
  }
  return stream_->in;
}

int InputFile::release() {
  if (stream_) throw std::logic_error("InputFile::release after stream");
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

std::string readRegularFile(const std::filesystem::path& file, const std::string& what, std::size_t maxBytes) {
  auto fail = [&](const std::string& why) { return FileReadError(file, what, why); };
  std::uint64_t size = 0;
  Descriptor fd(openChecked(file, what, maxBytes, size));
  std::string data;
  data.resize(static_cast<std::size_t>(size));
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
