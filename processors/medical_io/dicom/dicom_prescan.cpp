#include "medical_io/dicom/dicom_prescan.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string_view>
#include <vector>

#include <gdcmDicts.h>
#include <gdcmGlobal.h>
#include <gdcmVR.h>

#include "medical_io/dicom/dicom_gdcm.h"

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

// GDCM's image reader takes the image attributes (Samples per Pixel, Rows,
// Pixel Spacing, Image Position, the functional groups of enhanced files...)
// through gdcm::Attribute, which asserts (aborts the process: Debian builds
// GDCM with assertions) when the element's VR is not compatible with the
// dictionary's (fuzz/findings: (0028,0002) as UL). The groups it reads them
// from are checked against GDCM's own dictionary, with GDCM's own notion of
// compatible (UN and the dual VRs such as US or SS pass).
bool vrCheckedGroup(unsigned group) {
  return group == 0x0018 || group == 0x0020 || group == 0x0028 || group == 0x0054;
}

gdcm::VR dictionaryVr(unsigned group, unsigned element) {
  const gdcm::Dicts& dicts = gdcm::Global::GetInstance().GetDicts();
  return dicts.GetDictEntry(gdcm::Tag(static_cast<std::uint16_t>(group), static_cast<std::uint16_t>(element))).GetVR();
}

std::string hex4(unsigned v) {
  char s[5];
  std::snprintf(s, sizeof s, "%04X", v & 0xFFFFu);
  return s;
}

// Nesting deeper than this is refused: real files nest a few levels
// (functional groups: 3), and the walk recurses once per level.
constexpr int kMaxDepth = 16;
constexpr std::uint32_t kUndefined = 0xFFFFFFFFu;

class Walker {
 public:
  explicit Walker(const std::filesystem::path& file) : in_(file, std::ios::binary) {
    in_.seekg(0, std::ios::end);
    size_ = static_cast<std::uint64_t>(in_.tellg());
    in_.seekg(0);
  }
  bool ok() const { return static_cast<bool>(in_); }
  std::uint64_t size() const { return size_; }

  // Element headers come one after another, so they are read through a
  // window of the file (one seek and read per kWindow bytes, not per
  // header); a read past the window (after a skipped value) moves it.
  bool read(std::uint64_t at, void* out, std::size_t n) {
    if (at > size_ || n > size_ - at) return false;
    if (n > kWindow) {
      in_.clear();
      in_.seekg(static_cast<std::streamoff>(at));
      in_.read(static_cast<char*>(out), static_cast<std::streamsize>(n));
      return static_cast<bool>(in_);
    }
    if (at < windowStart_ || at + n > windowStart_ + window_.size()) {
      window_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(kWindow, size_ - at)));
      in_.clear();
      in_.seekg(static_cast<std::streamoff>(at));
      in_.read(window_.data(), static_cast<std::streamsize>(window_.size()));
      windowStart_ = at;
      if (!in_) {
        window_.clear();
        return false;
      }
    }
    std::memcpy(out, window_.data() + (at - windowStart_), n);
    return true;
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
  static std::uint32_t u16(const unsigned char* p, bool big) {
    return big ? (p[0] << 8u) | p[1] : p[0] | (p[1] << 8u);
  }
  static std::uint32_t u32(const unsigned char* p, bool big) {
    return big ? (std::uint32_t{p[0]} << 24) | (p[1] << 16u) | (p[2] << 8u) | p[3]
               : p[0] | (p[1] << 8u) | (p[2] << 16u) | (std::uint32_t{p[3]} << 24);
  }

 private:
  static constexpr std::size_t kWindow = 16384;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::vector<char> window_;
  std::uint64_t windowStart_ = 0;
};

// One element's header as the walk read it.
struct Header {
  unsigned group = 0, element = 0;
  std::uint64_t size = 8;   // bytes of tag, VR and length
  std::uint32_t length = 0;
  bool sequence = false;    // SQ (explicit), or what an implicit data set holds as one
  std::string vr;           // explicit VR data sets only
  std::string tag() const { return "(" + hex4(group) + "," + hex4(element) + ")"; }
};

class Prescan {
 public:
  explicit Prescan(const std::filesystem::path& file) : file_(file), w_(file) {}

  std::optional<std::string> run();
  const std::optional<DicomPixelDataSpan>& pixelData() const { return pixelData_; }

 private:
  std::optional<std::string> fail(const std::string& what) const { return file_.string() + ": " + what; }
  // Reads the element header at `pos` of the data set (not the meta group).
  std::optional<std::string> header(std::uint64_t pos, Header& h);
  // The elements from `pos` up to `end` (an item or sequence of defined
  // length), or up to the item delimiter when `end` is nullopt.
  std::optional<std::string> elements(std::uint64_t& pos, std::optional<std::uint64_t> end, int depth);
  // The items of a sequence (or the fragments of encapsulated pixel data)
  // whose value starts at `pos`.
  std::optional<std::string> items(std::uint64_t& pos, const Header& sq, int depth, bool fragments);
  // A sequence or item delimiter must have length 0 (PS3.5 7.5); GDCM reads
  // any other length as a value and allocates it (4 GB from a flipped bit).
  std::optional<std::string> emptyDelimiter(std::uint64_t pos, const Header& d) const {
    if (d.length == 0) return std::nullopt;
    return fail("the delimiter " + d.tag() + " at byte " + std::to_string(pos) + " claims " + std::to_string(d.length) +
                " bytes where it must have none; the file is damaged");
  }
  // The items of a UN element of undefined length, in implicit VR little
  // endian (see value()).
  std::optional<std::string> implicitItems(std::uint64_t& pos, const Header& un, int depth);
  // One element of the data set, its header already read; moves `pos` past it.
  std::optional<std::string> value(std::uint64_t& pos, const Header& h, int depth);

  std::filesystem::path file_;
  Walker w_;
  bool explicitVr_ = true, big_ = false;
  std::string transferSyntax_;
  std::optional<DicomPixelDataSpan> pixelData_;
};

std::optional<std::string> Prescan::header(std::uint64_t pos, Header& h) {
  unsigned char b[12];
  if (!w_.read(pos, b, 8)) return fail("the file ends inside the element header at byte " + std::to_string(pos));
  h = Header{};
  h.group = Walker::u16(b, big_);
  h.element = Walker::u16(b + 2, big_);
  if (h.group == 0xFFFE) {  // item and delimiters: tag and a 4-byte length, never a VR
    h.length = Walker::u32(b + 4, big_);
    return std::nullopt;
  }
  if (!explicitVr_) {
    h.length = Walker::u32(b + 4, big_);
    h.sequence = h.length == kUndefined ? !(h.group == 0x7FE0 && h.element == 0x0010)
                                        : dictionaryVr(h.group, h.element) == gdcm::VR::SQ;
    return std::nullopt;
  }
  const char v0 = static_cast<char>(b[4]), v1 = static_cast<char>(b[5]);
  const KnownVr* vr = knownVr(v0, v1);
  if (!vr)
    return fail("byte " + std::to_string(pos) + " is no DICOM data element (tag " + h.tag() +
                " without a value representation); the file is damaged");
  if (vr->longLength) {
    if (!w_.read(pos, b, 12)) return fail("the file ends inside element " + h.tag());
    h.size = 12;
    h.length = Walker::u32(b + 8, big_);
  } else {
    h.length = Walker::u16(b + 6, big_);
  }
  h.sequence = vr->name == "SQ";
  h.vr = std::string(vr->name);
  if (vrCheckedGroup(h.group)) {
    const gdcm::VR expected = dictionaryVr(h.group, h.element);
    const gdcm::VR found = gdcm::VR::GetVRTypeFromFile(std::string{v0, v1}.c_str());
    if (expected != gdcm::VR::INVALID && !expected.Compatible(found))
      return fail("element " + h.tag() + " has the value representation " + std::string{v0, v1} + ", not " +
                  gdcm::VR::GetVRString(expected) + "; the file is damaged");
  }
  return std::nullopt;
}

std::optional<std::string> Prescan::implicitItems(std::uint64_t& pos, const Header& un, int depth) {
  const bool wasExplicit = explicitVr_, wasBig = big_;
  explicitVr_ = false;
  big_ = false;
  pos += un.size;
  std::optional<std::string> problem = items(pos, un, depth, false);
  explicitVr_ = wasExplicit;
  big_ = wasBig;
  if (!problem) return std::nullopt;
  return *problem + " (inside " + un.tag() + ", UN of undefined length, whose items must be implicit VR little endian: PS3.5 6.2.2)";
}

std::optional<std::string> Prescan::value(std::uint64_t& pos, const Header& h, int depth) {
  const std::uint64_t start = pos + h.size;
  if (h.length == kUndefined) {
    const bool pixelData = h.group == 0x7FE0 && h.element == 0x0010;
    if (explicitVr_ && !h.sequence && !pixelData) {
      // UN of undefined length holds items in implicit VR little endian,
      // whatever the data set's encoding (PS3.5 6.2.2), and GDCM reads them
      // so; the walk follows them the same way. Where they are not (a
      // writer that kept them explicit), GDCM retries the whole file as
      // explicit without checking any length (a flipped bit made it
      // allocate 1.2 GB), so such a file is refused. Any other VR cannot
      // have an undefined length (GDCM asserts on one).
      if (h.vr == "UN") return implicitItems(pos, h, depth);
      return fail("element " + h.tag() + " has an undefined length but the value representation " + h.vr +
                  " (only sequences, UN and encapsulated pixel data have one); the file is damaged");
    }
    pos = start;
    if (depth == 0 && pixelData) pixelData_ = DicomPixelDataSpan{start, 0, true, big_, false, transferSyntax_};
    return items(pos, h, depth, !h.sequence);
  }
  const std::uint64_t left = w_.size() - start;
  if (h.length > left)
    return fail("element " + h.tag() + " at byte " + std::to_string(pos) + " claims " + std::to_string(h.length) +
                " bytes, but only " + std::to_string(left) + " are left in the file (a damaged or truncated file)");
  pos = start;
  if (h.sequence) return items(pos, h, depth, false);
  if (depth == 0 && h.group == 0x7FE0 && h.element == 0x0010)
    pixelData_ = DicomPixelDataSpan{start, h.length, false, big_, !explicitVr_ || h.vr == "OW", transferSyntax_};
  pos = start + h.length;
  return std::nullopt;
}

std::optional<std::string> Prescan::items(std::uint64_t& pos, const Header& sq, int depth, bool fragments) {
  if (depth >= kMaxDepth)
    return fail("element " + sq.tag() + " nests sequences more than " + std::to_string(kMaxDepth) +
                " deep; the file is damaged");
  const bool defined = sq.length != kUndefined;
  const std::uint64_t end = defined ? pos + sq.length : w_.size();
  while (!defined || pos < end) {
    Header item;
    if (auto p = header(pos, item)) return p;
    if (item.group != 0xFFFE)
      return fail("element " + sq.tag() + " holds " + item.tag() + " at byte " + std::to_string(pos) +
                  " where an item belongs; the file is damaged");
    if (item.element == 0xE0DD) {  // sequence delimiter
      if (auto p = emptyDelimiter(pos, item)) return p;
      pos += 8;
      if (defined) return fail("sequence " + sq.tag() + " of defined length holds a sequence delimiter");
      return std::nullopt;
    }
    if (item.element != 0xE000)
      return fail("element " + sq.tag() + " holds the delimiter " + item.tag() + " where an item belongs");
    pos += 8;
    if (item.length == kUndefined) {
      if (fragments) return fail("a fragment of the pixel data " + sq.tag() + " has an undefined length");
      if (auto p = elements(pos, std::nullopt, depth + 1)) return p;
    } else {
      if (pos > end || item.length > end - pos)
        return fail("an item of " + sq.tag() + " at byte " + std::to_string(pos - 8) + " claims " +
                    std::to_string(item.length) + " bytes, more than " + (defined ? "its sequence" : "the file") +
                    " holds (a damaged or truncated file)");
      const std::uint64_t itemEnd = pos + item.length;
      if (!fragments) {
        if (auto p = elements(pos, itemEnd, depth + 1)) return p;
      }
      pos = itemEnd;
    }
  }
  if (pos != end) return fail("the items of " + sq.tag() + " overrun its length; the file is damaged");
  return std::nullopt;
}

std::optional<std::string> Prescan::elements(std::uint64_t& pos, std::optional<std::uint64_t> end, int depth) {
  while (end ? pos < *end : true) {
    Header h;
    if (auto p = header(pos, h)) return p;
    if (h.group == 0xFFFE) {
      if (!end && h.element == 0xE00D) {  // item delimiter
        if (auto p = emptyDelimiter(pos, h)) return p;
        pos += 8;
        return std::nullopt;
      }
      return fail("a delimiter " + h.tag() + " at byte " + std::to_string(pos) + " outside its place");
    }
    if (auto p = value(pos, h, depth)) return p;
  }
  if (pos != *end) return fail("the elements of an item overrun its length; the file is damaged");
  return std::nullopt;
}

std::optional<std::string> Prescan::run() {
  if (!w_.ok()) return fail("cannot open the file");
  std::uint64_t pos = 0;
  char magic[4];
  const bool preamble = w_.read(128, magic, 4) && std::string_view(magic, 4) == "DICM";
  if (preamble) {
    pos = 132;
  } else {
    // No preamble (an old or stripped file): the data set starts at once,
    // with the meta group or the identifying group 0008.
    unsigned char first[2];
    if (!w_.read(0, first, 2)) return fail("too short for a DICOM file");
    const unsigned group = first[0] | (first[1] << 8u);
    if (group != 0x0002 && group != 0x0008) return fail("no DICOM preamble and no DICOM data element at its start");
  }

  // The file meta group: always explicit VR little endian.
  std::string transferSyntax;
  bool metaSeen = false;
  while (pos + 8 <= w_.size()) {
    unsigned char h[12];
    if (!w_.read(pos, h, 8)) break;
    if ((h[0] | (h[1] << 8u)) != 0x0002) break;
    metaSeen = true;
    const unsigned element = Walker::u16(h + 2, false);
    const std::string tag = "(0002," + hex4(element) + ")";
    const char v0 = static_cast<char>(h[4]), v1 = static_cast<char>(h[5]);
    const KnownVr* vr = knownVr(v0, v1);
    if (!vr)
      return fail("byte " + std::to_string(pos) + " is no DICOM data element (tag " + tag +
                  " without a value representation); the file is damaged");
    const char* expected = metaValueRepresentation(element);
    if (!expected) return fail("element " + tag + " is no file meta element; the file is damaged");
    if (expected[0] != v0 || expected[1] != v1)
      return fail("file meta element " + tag + " has the value representation " + std::string{v0, v1} + ", not " +
                  expected + "; the file is damaged");
    std::uint64_t header = 8, length = 0;
    if (vr->longLength) {
      if (!w_.read(pos, h, 12)) return fail("the file ends inside element " + tag);
      header = 12;
      length = Walker::u32(h + 8, false);
    } else {
      length = Walker::u16(h + 6, false);
    }
    // The meta group has no undefined length (GDCM asserts on one).
    if (length == kUndefined)
      return fail("element " + tag + " of the file meta information has an undefined length; the file is damaged");
    const std::uint64_t left = w_.size() - pos - header;
    if (length > left)
      return fail("element " + tag + " at byte " + std::to_string(pos) + " claims " + std::to_string(length) +
                  " bytes, but only " + std::to_string(left) + " are left in the file (a damaged or truncated file)");
    if (element == 0x0010 && length < 256) {
      std::string uid(static_cast<std::size_t>(length), '\0');
      if (w_.read(pos + header, uid.data(), uid.size())) {
        while (!uid.empty() && (uid.back() == '\0' || uid.back() == ' ')) uid.pop_back();
        transferSyntax = uid;
      }
    }
    pos += header + length;
  }
  // After "DICM" the file meta information with its Transfer Syntax UID
  // must follow (PS3.10 7.1): without it GDCM guesses the data set's
  // encoding from its first bytes (fuzz/findings: it took a mutated data set
  // for big endian and allocated a swapped length of 4 GB), which this walk
  // cannot follow.
  if (preamble && !metaSeen) return fail("no file meta information (group 0002) after the DICM prefix; the file is damaged");
  if (metaSeen && transferSyntax.empty())
    return fail("the file meta information has no Transfer Syntax UID (0002,0010); the file is damaged");
  if (metaSeen && pos + 8 > w_.size())
    return fail("nothing follows the file meta information (no data set); the file is truncated");
  transferSyntax_ = transferSyntax;
  if (transferSyntax == "1.2.840.10008.1.2") explicitVr_ = false;
  else if (transferSyntax == "1.2.840.10008.1.2.2") big_ = true;
  else if (transferSyntax == "1.2.840.10008.1.2.1.99") return std::nullopt;  // deflated: GDCM inflates it

  while (pos + 8 <= w_.size()) {
    unsigned char h[8];
    if (!w_.read(pos, h, 8)) break;
    // Zero bytes after the last element: padding some writers leave. Only
    // if nothing but zeros follows: GDCM reads on past zeros inside a file.
    if (std::all_of(h, h + 8, [](unsigned char c) { return c == 0; })) {
      if (w_.zerosFrom(pos)) return std::nullopt;
      return fail("byte " + std::to_string(pos) +
                  " starts zero bytes inside the data set, with more data after them; the file is damaged");
    }
    Header e;
    if (auto p = header(pos, e)) return p;
    if (e.group == 0xFFFE) return fail("a delimiter " + e.tag() + " at byte " + std::to_string(pos) + " outside a sequence");
    if (e.group == 0x0002) return fail("element " + e.tag() + " of the file meta group inside the data set");
    if (auto p = value(pos, e, 0)) return p;
  }
  // Fewer bytes than an element header after the last element: GDCM asserts
  // (aborts) on reading them, zeros too once they hold a tag (4 to 7 bytes:
  // fuzz/corpus/dicom/regression-trailing-zeros.dcm); up to 3 zero bytes it
  // passes over.
  if (pos < w_.size() && (w_.size() - pos >= 4 || !w_.zerosFrom(pos)))
    return fail("the file ends inside a data element (its last " + std::to_string(w_.size() - pos) +
                " bytes); the file is truncated or damaged");
  return std::nullopt;
}

}  // namespace

std::optional<std::string> dicomElementProblem(const std::filesystem::path& file,
                                               std::optional<DicomPixelDataSpan>* pixelData) {
  prepareGdcm();  // the walk looks VRs up in GDCM's dictionary
  Prescan scan(file);
  auto problem = scan.run();
  if (pixelData) *pixelData = problem ? std::nullopt : scan.pixelData();
  return problem;
}

}  // namespace voxflow::io
