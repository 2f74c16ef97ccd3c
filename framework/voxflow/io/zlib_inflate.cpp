#include "voxflow/io/zlib_inflate.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <string>

#include <zlib.h>

#include "voxflow/io/byte_count.h"

namespace voxflow::io {

std::vector<std::byte> inflateExactly(const std::filesystem::path& path, std::uint64_t offset, std::uint64_t bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  in.seekg(static_cast<std::streamoff>(offset));
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) throw std::runtime_error(path.string() + ": zlib cannot start");  // zlib or gzip
  std::vector<std::byte> out;
  std::vector<unsigned char> buffer(1 << 16);
  std::uint64_t produced = 0;
  int status = Z_OK;
  while (produced < bytes) {
    if (z.avail_in == 0) {
      in.read(reinterpret_cast<char*>(buffer.data()), static_cast<std::streamsize>(buffer.size()));
      z.avail_in = static_cast<uInt>(in.gcount());
      z.next_in = buffer.data();
      if (z.avail_in == 0) break;  // the file ends
    }
    if (out.size() == produced) {
      out.resize(static_cast<std::size_t>(std::min<std::uint64_t>(bytes, std::max<std::uint64_t>(2 * produced, 1 << 24))));
    }
    const std::uint64_t room = out.size() - produced;
    z.next_out = reinterpret_cast<Bytef*>(out.data() + produced);
    z.avail_out = static_cast<uInt>(std::min<std::uint64_t>(room, 1u << 30));
    const uInt before = z.avail_out;
    status = inflate(&z, Z_NO_FLUSH);
    produced += before - z.avail_out;
    if (status == Z_STREAM_END) break;
    if (status != Z_OK && status != Z_BUF_ERROR) {
      inflateEnd(&z);
      throw std::runtime_error(path.string() + ": corrupt compressed data (zlib: " + (z.msg ? z.msg : "error") + ")");
    }
  }
  inflateEnd(&z);
  if (produced < bytes) {
    throw std::runtime_error(path.string() + ": the header claims " + formatByteCount(bytes) +
                             " of voxels but the compressed data holds only " + formatByteCount(produced));
  }
  out.resize(static_cast<std::size_t>(bytes));
  return out;
}

}  // namespace voxflow::io
