#include "voxflow/io/input_file.h"

#include <stdexcept>
#include <string>

namespace voxflow::io {

std::uint64_t requireRegularFile(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw std::runtime_error(path.string() + ": file not found");
  const char* kind = nullptr;
  switch (st.type()) {
    case fs::file_type::regular: {
      const std::uint64_t size = fs::file_size(path, ec);
      if (ec) throw std::runtime_error(path.string() + ": cannot get its size: " + ec.message());
      return size;
    }
    case fs::file_type::directory: kind = "a folder"; break;
    case fs::file_type::fifo: kind = "a FIFO (named pipe)"; break;
    case fs::file_type::character: kind = "a character device"; break;
    case fs::file_type::block: kind = "a block device"; break;
    case fs::file_type::socket: kind = "a socket"; break;
    default: kind = "not a file"; break;
  }
  throw std::runtime_error(path.string() + ": is " + std::string(kind) +
                           ", not a regular file; a volume must be read from a file");
}

bool isFolder(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec);
}

}  // namespace voxflow::io
