#pragma once
// Reading a whole input file that must be an ordinary file of bounded size.
// Only existence used to be checked, so a FIFO given as a workspace blocked
// forever and /dev/zero grew until the allocation failed. Here the file is
// opened without blocking, checked with fstat on that same descriptor (no
// window between check and read), and read only up to a limit.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace voxflow {

// What went wrong, naming the file: "x.json: cannot open the workspace
// file: not a regular file (a FIFO)"; reason() is the part after the last colon.
class FileReadError : public std::runtime_error {
 public:
  FileReadError(const std::filesystem::path& file, const std::string& what, std::string reason)
      : std::runtime_error(file.string() + ": cannot open the " + what + ": " + reason), reason_(std::move(reason)) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

// Workspaces, scripts and the editor's state files: a 50,000-processor
// workspace is about 5 MB, so 64 MiB leaves room and bounds what parsing costs.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t(64) << 20;

// The contents of `file`. Throws FileReadError when it does not exist, is not
// a regular file (a folder, FIFO, socket or device), is larger than
// maxBytes, or cannot be read. `what` names it in messages ("workspace").
std::string readRegularFile(const std::filesystem::path& file, const std::string& what,
                            std::size_t maxBytes = kMaxTextFileBytes);

// Why `file` is no regular file of at most maxBytes, or nullopt. For a check
// before handing the path to code that opens it itself (dlopen, nifticlib):
// where the program reads the bytes, it opens with InputFile instead, so that
// what was checked is what is read.
std::optional<std::string> whyNotRegularFile(const std::filesystem::path& file, std::size_t maxBytes);

// An input file opened for reading and checked on that descriptor: the one
// way files from outside (volumes, meshes, composites, headers) are opened.
// Volume data has no fixed size limit (the allocation limit of
// io/size_limits.h bounds what is made of it); text files do.
class InputFile {
 public:
  // Throws FileReadError (what: "volume file", "glTF file", ...).
  InputFile(const std::filesystem::path& file, const std::string& what,
            std::uint64_t maxBytes = std::numeric_limits<std::uint64_t>::max());
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // The size fstat gave when it was opened.
  std::uint64_t size() const { return size_; }
  // A buffered, seekable stream over the descriptor (made on first use).
  std::istream& stream();
  // Gives the descriptor away (to gzdopen, say); the caller closes it. No
  // stream may have been made.
  int release();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  struct Stream;
  std::unique_ptr<Stream> stream_;
};

}  // namespace voxflow
