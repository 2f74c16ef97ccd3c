#include "voxflow/io/dicom_prescan.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string_view>

namespace voxflow::io {
namespace {

// The value representations of PS3.5 6.2 that GDCM 3.0 knows (not the 64-bit
// OV, SV, UV of 2019: it asserts on them), and whether the length field is 4
// bytes after 2 reserved ones (PS3.5 7.1.2) rather than 2. GDCM reads an
// element whose VR is none of these as implicit VR (a 4-byte length from the
// VR's bytes on), which is how a damaged file makes it allocate gigabytes:
// such a file is refused.
struct KnownVr {
  std::string_view name;
  bool longLength;
};
constexpr std::array<KnownVr, 31> kVrs = {{
    {"AE", false}, {"AS", false}, {"AT", false}, {"CS", false}, {"DA", false}, {"DS", false}, {"DT", false},
    {"FD", false}, {"FL", false}, {"IS", false}, {"LO", false}, {"LT", false}, {"OB", true},  {"OD", true},
    {"OF", true},  {"OL", true},  {"OW", true},  {"PN", false}, {"SH", false}, {"SL", false}, {"SQ", true},
    {"SS", false}, {"ST", false}, {"TM", false}, {"UC", true},  {"UI", false}, {"UL", false}, {"UN", true},
    {"UR", true},  {"US", false}, {"UT", true}}};

const KnownVr* knownVr(char a, char b) {
  const char vr[2] = {a, b};
  for (const auto& v : kVrs)
    if (v.name == std::string_view(vr, 2)) return &v;
  return nullptr;
}

// The file meta elements (PS3.10 7.1) and their VRs: GDCM asserts on meta
// information it does not expect, so nothing else is let through.
const char* metaValueRepresentation(unsigned element) {
  switch (element) {
    case 0x0000: return "UL";
    case 0x0001: return "OB";
    case 0x0002: case 0x0003: case 0x0010: case 0x0012: case 0x0100: return "UI";
    case 0x0013: return "SH";
    case 0x0016: case 0x0017: case 0x0018: return "AE";
    case 0x0026: case 0x0027: case 0x0028: return "UR";
    case 0x0102: return "OB";
    default: return nullptr;
  }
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
  // Whether every byte from `at` to the end is zero.
  bool zerosFrom(std::uint64_t at) {
    char chunk[65536];
    while (at < size_) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(sizeof chunk, size_ - at));
      if (!read(at, chunk, n)) return false;
      if (!std::all_of(chunk, chunk + n, [](char c) { return c == 0; })) return false;
      at += n;
    }
    return true;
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
  if (w.read(128, magic, 4) && std::string_view(magic, 4) == "DICM") {
    pos = 132;
  } else {
    // No preamble (an old or stripped file): the data set starts at once,
    // with the meta group or the identifying group 0008.
    unsigned char first[2];
    if (!w.read(0, first, 2)) return file.string() + ": too short for a DICOM file";
    const unsigned group = first[0] | (first[1] << 8u);
    if (group != 0x0002 && group != 0x0008)
      return file.string() + ": no DICOM preamble and no DICOM data element at its start";
  }

  bool explicitVr = true, big = false, meta = true;
  std::string transferSyntax;
  while (pos + 8 <= w.size()) {
    unsigned char h[12];
    if (!w.read(pos, h, 8)) break;
    // Zero bytes after the last element: padding some writers leave. Only
    // if nothing but zeros follows: GDCM reads on past zeros inside a file.
    if (std::all_of(h, h + 8, [](unsigned char c) { return c == 0; })) {
      if (w.zerosFrom(pos)) return std::nullopt;
      return file.string() + ": byte " + std::to_string(pos) +
             " starts zero bytes inside the data set, with more data after them; the file is damaged";
    }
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
      const KnownVr* vr = knownVr(v0, v1);
      if (!vr)
        return file.string() + ": byte " + std::to_string(pos) + " is no DICOM data element (tag " + tag +
               " without a value representation); the file is damaged";
      if (metaNow) {
        const char* expected = metaValueRepresentation(element);
        if (!expected)
          return file.string() + ": element " + tag + " is no file meta element; the file is damaged";
        if (expected[0] != v0 || expected[1] != v1)
          return file.string() + ": file meta element " + tag + " has the value representation " +
                 std::string{v0, v1} + ", not " + expected + "; the file is damaged";
      }
      if (vr->longLength) {
        if (!w.read(pos, h, 12)) return file.string() + ": the file ends inside element " + tag;
        header = 12;
        length = w.u32(h + 8, b);
      } else {
        length = w.u16(h + 6, b);
      }
    } else {
      length = w.u32(h + 4, b);
    }
    if (length == 0xFFFFFFFFu) {
      // The meta group has none (GDCM asserts on one); elsewhere GDCM reads
      // it item by item.
      if (metaNow)
        return file.string() + ": element " + tag + " of the file meta information has an undefined length; the " +
               "file is damaged";
      return std::nullopt;
    }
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
  if (meta && pos > 132)
    return file.string() + ": nothing follows the file meta information (no data set); the file is truncated";
  // Fewer bytes than an element header after the last element: GDCM asserts
  // (aborts) on reading them, so they are refused unless they are padding.
  if (pos < w.size() && !w.zerosFrom(pos))
    return file.string() + ": the file ends inside a data element (its last " + std::to_string(w.size() - pos) +
           " bytes); the file is truncated or damaged";
  return std::nullopt;
}

}  // namespace voxflow::io
