#pragma once
// Bytes of test files, written by the module's tests themselves: values
// packed in either byte order, and gzip files of "stored" (uncompressed)
// deflate blocks, valid for zlib, so that a reader's gzip path is exercised
// without the tests linking zlib.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace voxflow::test {

template <typename T>
std::string pack(const std::vector<T>& values, bool bigEndian = false) {
  std::string out;
  for (T v : values) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (bigEndian) std::reverse(b, b + sizeof(T));
    out.append(reinterpret_cast<const char*>(b), sizeof(T));
  }
  return out;
}

inline std::uint32_t crc32(const std::string& data) {
  std::uint32_t table[256];
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char ch : data) crc = table[(crc ^ ch) & 0xFF] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

inline std::string gzipStored(const std::string& data) {
  std::string out("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03", 10);
  std::size_t pos = 0;
  do {
    const std::size_t len = std::min<std::size_t>(65535, data.size() - pos);
    const bool last = pos + len == data.size();
    out.push_back(last ? 1 : 0);
    const std::uint16_t l = static_cast<std::uint16_t>(len), nl = static_cast<std::uint16_t>(~l);
    out += pack(std::vector<std::uint16_t>{l, nl});
    out.append(data, pos, len);
    pos += len;
  } while (pos < data.size());
  out += pack(std::vector<std::uint32_t>{crc32(data), static_cast<std::uint32_t>(data.size())});
  return out;
}

}  // namespace voxflow::test
