#include "voxflow/io/zlib_inflate.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "voxflow/io/byte_count.h"
#include "voxflow/io/gzip_reader.h"

namespace voxflow::io {

std::vector<std::byte> inflateExactly(const std::filesystem::path& path, std::uint64_t offset, std::uint64_t bytes) {
  GzipReader in(path, GzipReader::Format::ZlibOrGzip, offset);
  std::vector<std::byte> out;
  std::uint64_t produced = 0;
  while (produced < bytes) {
    // Grows only as data arrives: a header that lies about the size costs
    // no more than the stream really holds.
    out.resize(static_cast<std::size_t>(std::min<std::uint64_t>(bytes, std::max<std::uint64_t>(2 * produced, 1 << 24))));
    const std::size_t want = out.size() - static_cast<std::size_t>(produced);
    const std::size_t got = in.read(out.data() + produced, want);
    produced += got;
    if (got < want) break;
  }
  if (produced < bytes) {
    throw std::runtime_error(path.string() + ": the header claims " + formatByteCount(bytes) +
                             " of voxels but the compressed data holds only " + formatByteCount(produced) +
                             (in.truncated() ? " (the stream is cut off)" : ""));
  }
  return out;
}

}  // namespace voxflow::io
