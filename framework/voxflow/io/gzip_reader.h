#pragma once
// Sequential reading of a file that may or may not be gzip-compressed
// (zlib's transparent mode), with errors that name the file. The NIfTI reader
// uses it for .nii and .nii.gz alike.
#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace voxflow::io {

class GzipReader {
 public:
  // Throws std::runtime_error when the file cannot be opened.
  explicit GzipReader(const std::filesystem::path& path);
  ~GzipReader();
  GzipReader(const GzipReader&) = delete;
  GzipReader& operator=(const GzipReader&) = delete;

  // Reads up to `n` bytes into `dst` and returns how many were read; fewer
  // than `n` only at the end of the data. A gzip stream that ends early is an
  // end of data too (see truncated()), corrupt compressed data throws.
  std::size_t read(void* dst, std::size_t n);
  // Reads and discards up to `n` bytes; returns how many there were.
  std::size_t skip(std::size_t n);

  // Whether the data is gzip-compressed (known once something was read).
  bool compressed() const;
  // Whether the gzip stream ended in the middle (a cut-off download).
  bool truncated() const { return truncated_; }
  // Bytes of (decompressed) data consumed so far.
  std::uint64_t position() const { return position_; }

 private:
  std::filesystem::path path_;
  void* file_ = nullptr;  // gzFile; kept opaque so zlib.h stays out of headers
  bool truncated_ = false;
  std::uint64_t position_ = 0;
};

}  // namespace voxflow::io
