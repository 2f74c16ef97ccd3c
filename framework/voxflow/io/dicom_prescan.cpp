#include "voxflow/io/dicom_prescan.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string_view>

namespace voxflow::io {
namespace {

// VRs whose length field is 4 bytes after 2 reserved ones (PS3.5 7.1.2).
bool hasLongLength(char a, char b) {
  static constexpr std::array<std::string_view, 13> kLong = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ",
                                                            "SV", "UC", "UN", "UR", "UT", "UV"};
  const char vr[2] = {a, b};
  for (auto v : kLong)
    if (v == std::string_view(vr, 2)) return true;
  return false;
}

std::string hex4(unsigned v) {
  char s[5];
  std::snprintf(s, sizeof s, "%04X", v & 0xFFFFu);
  return s;
}

class Walker {
 public:
  explicit Walker(const std::filesystem::path& file) : in_(file, std::ios::binary) {
    in_.seekg(0, std::ios::end);
    size_ = static_cast<std::uint64_t>(in_.tellg());
    in_.seekg(0);
  }
  bool ok() const { return static_cast<bool>(in_); }
  std::uint64_t size() const { return size_; }

  bool read(std::uint64_t at, void* out, std::size_t n) {
    if (at + n > size_) return false;
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
    in_.read(static_cast<char*>(out), static_cast<std::streamsize>(n));
    return static_cast<bool>(in_);
  }
  std::uint32_t u16(const unsigned char* p, bool big) const {
    return big ? (p[0] << 8u) | p[1] : p[0] | (p[1] << 8u);
  }
  std::uint32_t u32(const unsigned char* p, bool big) const {
    return big ? (std::uint32_t{p[0]} << 24) | (p[1] << 16u) | (p[2] << 8u) | p[3]
               : p[0] | (p[1] << 8u) | (p[2] << 16u) | (std::uint32_t{p[3]} << 24);
  }

 private:
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

}  // namespace

std::optional<std::string> dicomElementProblem(const std::filesystem::path& file) {
  Walker w(file);
  if (!w.ok()) return file.string() + ": cannot open the file";
  std::uint64_t pos = 0;
  char magic[4];
  if (w.read(128, magic, 4) && std::string_view(magic, 4) == "DICM") pos = 132;

  bool explicitVr = true, big = false, meta = true;
  std::string transferSyntax;
  while (pos + 8 <= w.size()) {
    unsigned char h[12];
    if (!w.read(pos, h, 8)) break;
    // Zero bytes after the last element: padding some writers leave (GDCM
    // stops there too).
    if (std::all_of(h, h + 8, [](unsigned char c) { return c == 0; })) return std::nullopt;
    // The meta group is always explicit little endian; the data set as its
    // transfer syntax says, from its first element on.
    const bool metaNow = meta && (h[0] | (h[1] << 8u)) == 0x0002;
    if (meta && !metaNow) {
      meta = false;
      if (transferSyntax == "1.2.840.10008.1.2") explicitVr = false;
      else if (transferSyntax == "1.2.840.10008.1.2.2") big = true;
      else if (transferSyntax == "1.2.840.10008.1.2.1.99") return std::nullopt;  // deflated: GDCM inflates it
    }
    const bool b = metaNow ? false : big;
    const bool ex = metaNow ? true : explicitVr;
    const unsigned group = w.u16(h, b), element = w.u16(h + 2, b);
    const std::string tag = "(" + hex4(group) + "," + hex4(element) + ")";
    std::uint64_t header = 8, length = 0;
    if (ex) {
      const char v0 = static_cast<char>(h[4]), v1 = static_cast<char>(h[5]);
      if (!std::isupper(static_cast<unsigned char>(v0)) || !std::isupper(static_cast<unsigned char>(v1)))
        return file.string() + ": byte " + std::to_string(pos) + " is no DICOM data element (tag " + tag +
               " without a value representation); the file is damaged";
      if (hasLongLength(v0, v1)) {
        if (!w.read(pos, h, 12)) return file.string() + ": the file ends inside element " + tag;
        header = 12;
        length = w.u32(h + 8, b);
      } else {
        length = w.u16(h + 6, b);
      }
    } else {
      length = w.u32(h + 4, b);
    }
    if (length == 0xFFFFFFFFu) return std::nullopt;  // undefined length: GDCM reads it item by item
    const std::uint64_t left = w.size() - pos - header;
    if (length > left)
      return file.string() + ": element " + tag + " at byte " + std::to_string(pos) + " claims " +
             std::to_string(length) + " bytes, but only " + std::to_string(left) +
             " are left in the file (a damaged or truncated file)";
    if (metaNow && group == 0x0002 && element == 0x0010 && length < 256) {
      std::string uid(static_cast<std::size_t>(length), '\0');
      if (w.read(pos + header, uid.data(), uid.size())) {
        while (!uid.empty() && (uid.back() == '\0' || uid.back() == ' ')) uid.pop_back();
        transferSyntax = uid;
      }
    }
    pos += header + length;
  }
  return std::nullopt;
}

}  // namespace voxflow::io
