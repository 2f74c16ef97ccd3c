#pragma once
// The one zlib wrapper: sequential reading of a file's data that may be
// deflate-compressed, with errors that name the file. The NIfTI reader reads
// .nii and .nii.gz through it (gzip or plain, told apart by the gzip magic);
// the MetaImage reader's compressed voxels (.zraw, a .mha's data after its
// header) are zlib or gzip streams from a given offset (inflateExactly in
// zlib_inflate.h is built on it). zlib's gz* functions read only gzip, not
// a zlib stream, so this uses inflate() itself; the file is opened with
// InputFile (regular_file.h) like every input.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>

namespace voxflow {
class InputFile;
}

namespace voxflow::io {

class GzipReader {
 public:
  enum class Format {
    GzipOrPlain,  // gzip when the data starts with its magic, else the bytes as they are
    ZlibOrGzip,   // compressed data in either wrapping (a MetaImage's CompressedData)
  };
  // Throws FileReadError (regular_file.h) when the file cannot be opened,
  // std::runtime_error when `offset` lies past its end.
  explicit GzipReader(const std::filesystem::path& path, Format format = Format::GzipOrPlain,
                      std::uint64_t offset = 0);
  ~GzipReader();
  GzipReader(const GzipReader&) = delete;
  GzipReader& operator=(const GzipReader&) = delete;

  // Reads up to `n` bytes into `dst` and returns how many were read; fewer
  // than `n` only at the end of the data. A stream that ends early is an end
  // of data too (see truncated()); corrupt compressed data throws.
  std::size_t read(void* dst, std::size_t n);
  // Reads and discards up to `n` bytes; returns how many there were.
  std::size_t skip(std::size_t n);

  // Whether the data is compressed.
  bool compressed() const { return compressed_; }
  // Whether the compressed stream ended in the middle (a cut-off download).
  bool truncated() const { return truncated_; }
  // Bytes of (decompressed) data consumed so far.
  std::uint64_t position() const { return position_; }
  // The size of the file on disk, as fstat gave it when it was opened.
  std::uint64_t fileSize() const;

 private:
  bool fill();  // more compressed input; false at the end of the file
  std::filesystem::path path_;
  std::unique_ptr<InputFile> file_;
  struct Inflater;
  std::unique_ptr<Inflater> z_;  // null for plain data; keeps zlib.h out of headers
  bool compressed_ = false;
  bool gzip_ = false;
  bool ended_ = false;
  bool truncated_ = false;
  std::uint64_t position_ = 0;
};

}  // namespace voxflow::io
