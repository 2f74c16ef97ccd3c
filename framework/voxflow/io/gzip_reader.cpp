#include "voxflow/io/gzip_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <zlib.h>

namespace voxflow::io {
namespace {
gzFile gz(void* f) { return static_cast<gzFile>(f); }
}  // namespace

GzipReader::GzipReader(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error(path.string() + ": file not found");
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error(path.string() + ": not a regular file");
  }
  file_ = gzopen(path.c_str(), "rb");
  if (!file_) {
    throw std::runtime_error(path.string() + ": cannot open: " + std::strerror(errno));
  }
  gzbuffer(gz(file_), 256 * 1024);  // fewer, larger reads: ~2x faster inflate here
}

GzipReader::~GzipReader() {
  if (file_) gzclose_r(gz(file_));
}

std::size_t GzipReader::read(void* dst, std::size_t n) {
  auto* out = static_cast<unsigned char*>(dst);
  std::size_t done = 0;
  while (done < n && !truncated_) {
    // gzread takes an unsigned int; stay well below its limit.
    const unsigned chunk = static_cast<unsigned>(std::min<std::size_t>(n - done, 1u << 30));
    const int got = gzread(gz(file_), out + done, chunk);
    if (got > 0) {
      done += static_cast<std::size_t>(got);
      position_ += static_cast<std::uint64_t>(got);
      continue;
    }
    int code = Z_OK;
    const char* message = gzerror(gz(file_), &code);
    if (code == Z_BUF_ERROR) {
      // zlib's "unexpected end of file": the compressed stream was cut off.
      truncated_ = true;
      break;
    }
    if (got < 0 || (code != Z_OK && code != Z_STREAM_END)) {
      std::string why = code == Z_ERRNO ? std::strerror(errno) : (message ? message : "unknown error");
      // zlib prefixes its message with the path we name already.
      const std::string prefix = path_.string() + ": ";
      if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
      throw std::runtime_error(path_.string() + ": " +
                               (code == Z_DATA_ERROR ? "corrupt compressed data: " : "read error: ") +
                               why + " (after " + std::to_string(position_) + " bytes)");
    }
    break;  // got == 0: end of file
  }
  return done;
}

std::size_t GzipReader::skip(std::size_t n) {
  std::vector<unsigned char> scratch(std::min<std::size_t>(n, 64 * 1024));
  std::size_t done = 0;
  while (done < n) {
    const std::size_t want = std::min(scratch.size(), n - done);
    const std::size_t got = read(scratch.data(), want);
    done += got;
    if (got < want) break;
  }
  return done;
}

bool GzipReader::compressed() const { return gzdirect(gz(file_)) == 0; }

}  // namespace voxflow::io
