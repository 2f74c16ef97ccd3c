#include "medical_io/nrrd/nrrd_header.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "voxflow/io/header_lines.h"
#include "voxflow/io/referenced_file.h"
#include "voxflow/io/regular_file.h"
#include "voxflow/io/size_limits.h"

namespace voxflow {
namespace {

// Slicer writes one line per segment field; hundreds of segments make a
// header of a few hundred kB. 16 MB of header is far beyond any real one.
constexpr std::uint64_t kMaxHeaderBytes = std::uint64_t{16} << 20;
constexpr int kMaxDimension = 16;  // teem's NRRD_DIM_MAX

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

struct TypeName {
  const char* name;
  const char* canonical;
  std::size_t size;
};

// The type names of the NRRD format (teem's airEnum of types), lower case.
constexpr std::array<TypeName, 34> kTypes{{
    {"signed char", "int8", 1},        {"int8", "int8", 1},
    {"int8_t", "int8", 1},             {"uchar", "uint8", 1},
    {"unsigned char", "uint8", 1},     {"uint8", "uint8", 1},
    {"uint8_t", "uint8", 1},           {"short", "int16", 2},
    {"short int", "int16", 2},         {"signed short", "int16", 2},
    {"signed short int", "int16", 2},  {"int16", "int16", 2},
    {"int16_t", "int16", 2},           {"ushort", "uint16", 2},
    {"unsigned short", "uint16", 2},   {"unsigned short int", "uint16", 2},
    {"uint16", "uint16", 2},           {"uint16_t", "uint16", 2},
    {"int", "int32", 4},               {"signed int", "int32", 4},
    {"int32", "int32", 4},             {"int32_t", "int32", 4},
    {"uint", "uint32", 4},             {"unsigned int", "uint32", 4},
    {"uint32", "uint32", 4},           {"uint32_t", "uint32", 4},
    {"longlong", "int64", 8},          {"long long", "int64", 8},
    {"long long int", "int64", 8},     {"int64", "int64", 8},
    {"ulonglong", "uint64", 8},        {"uint64", "uint64", 8},
    {"float", "float", 4},             {"double", "double", 8},
}};

std::optional<TypeName> typeOf(const std::string& text) {
  std::string t = lower(trim(text));
  // "signed long long int", "unsigned long long int" and their shorter forms.
  if (t == "signed long long" || t == "signed long long int" || t == "int64_t") return TypeName{"", "int64", 8};
  if (t == "unsigned long long" || t == "unsigned long long int" || t == "uint64_t") return TypeName{"", "uint64", 8};
  for (const TypeName& n : kTypes)
    if (t == n.name) return n;
  return std::nullopt;
}

// Space names (teem's airEnum of spaces) and the canonical name kept.
std::optional<std::string> spaceOf(const std::string& text) {
  static const std::map<std::string, std::string> kSpaces{
      {"right-anterior-superior", "right-anterior-superior"}, {"ras", "right-anterior-superior"},
      {"left-anterior-superior", "left-anterior-superior"},   {"las", "left-anterior-superior"},
      {"left-posterior-superior", "left-posterior-superior"}, {"lps", "left-posterior-superior"},
      {"scanner-xyz", "scanner-xyz"},                         {"3d-right-handed", "3D-right-handed"},
      {"3d-left-handed", "3D-left-handed"},
  };
  const auto it = kSpaces.find(lower(trim(text)));
  if (it == kSpaces.end()) return std::nullopt;
  return it->second;
}

class HeaderParser {
 public:
  explicit HeaderParser(const std::filesystem::path& path) : path_(path) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_.string() + (line_ ? ": line " + std::to_string(line_) : std::string()) + ": " + what);
  }

  double number(const std::string& word, const std::string& field) const {
    const std::string w = lower(word);
    if (w == "nan") return std::numeric_limits<double>::quiet_NaN();
    double v = 0;
    const auto r = std::from_chars(word.data(), word.data() + word.size(), v);
    if (r.ec != std::errc() || r.ptr != word.data() + word.size() || !std::isfinite(v))
      fail("'" + field + "' has '" + word + "', not a finite number");
    return v;
  }

  std::int64_t integer(const std::string& text, const std::string& field) const {
    const std::string t = trim(text);
    std::int64_t v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || t.empty())
      fail("'" + field + "' is '" + t.substr(0, 40) + "', not a whole number");
    return v;
  }

  // "(1.5,0,0)" -> the vector; spaces inside the parentheses are allowed.
  glm::dvec3 vector(const std::string& text, const std::string& field) const {
    const std::string t = trim(text);
    if (t.size() < 2 || t.front() != '(' || t.back() != ')')
      fail("'" + field + "' has '" + t.substr(0, 60) + "', not a vector like (1,0,0)");
    std::vector<double> v;
    std::string inner = t.substr(1, t.size() - 2);
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = inner.find(',', start);
      const std::string part = trim(inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      const double d = number(part, field);
      if (std::isnan(d)) fail("'" + field + "' has a vector " + t + " with NaN in it");
      v.push_back(d);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (v.size() != 3)
      fail("'" + field + "' has the vector " + t + " of " + std::to_string(v.size()) +
           " components; a 3D space needs 3");
    return {v[0], v[1], v[2]};
  }

  // The tokens of `space directions`: "(..)" vectors (which may hold
  // spaces) and "none".
  std::vector<std::optional<glm::dvec3>> directions(const std::string& text) const {
    std::vector<std::optional<glm::dvec3>> out;
    std::size_t i = 0;
    while (i < text.size()) {
      if (std::isspace(static_cast<unsigned char>(text[i]))) {
        ++i;
      } else if (text[i] == '(') {
        const std::size_t close = text.find(')', i);
        if (close == std::string::npos) fail("'space directions' has a '(' without ')'");
        out.push_back(vector(text.substr(i, close - i + 1), "space directions"));
        i = close + 1;
      } else {
        std::size_t e = i;
        while (e < text.size() && !std::isspace(static_cast<unsigned char>(text[e]))) ++e;
        const std::string w = text.substr(i, e - i);
        if (lower(w) != "none") fail("'space directions' has '" + w.substr(0, 40) + "', neither a vector nor 'none'");
        out.push_back(std::nullopt);
        i = e;
      }
    }
    return out;
  }

  // Undoes the two escapes of key/value pairs: "\n" and "\\".
  static std::string unescaped(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '\\' && i + 1 < s.size() && (s[i + 1] == 'n' || s[i + 1] == '\\')) {
        out.push_back(s[i + 1] == 'n' ? '\n' : '\\');
        ++i;
      } else {
        out.push_back(s[i]);
      }
    }
    return out;
  }

  NrrdHeader parse() {
    InputFile file(path_, "NRRD header");
    std::istream& in = file.stream();
    std::string text;
    std::size_t lineNumber = 0;
    if (!io::readHeaderLine(in, text, path_, lineNumber)) fail("is empty, not an NRRD file");
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (!hasNrrdMagic(text))
      fail("does not start with \"NRRD000<n>\" (first line '" + text.substr(0, 40) + "'): not an NRRD file");
    NrrdHeader h;
    h.version = text[7] - '0';
    std::uint64_t bytes = text.size() + 1;
    std::map<std::string, std::string> fields;  // canonical field name -> value
    std::map<std::string, std::size_t> fieldLines;
    bool blank = false;
    while (io::readHeaderLine(in, text, path_, lineNumber)) {
      line_ = lineNumber;
      bytes += text.size() + 1;
      if (bytes > kMaxHeaderBytes) fail("the header runs past 16 MB without a blank line (not an NRRD header?)");
      if (!text.empty() && text.back() == '\r') text.pop_back();
      if (text.empty()) {
        blank = true;
        break;
      }
      if (text[0] == '#') continue;
      const std::size_t kv = text.find(":=");
      const std::size_t field = text.find(": ");
      if (kv != std::string::npos && (field == std::string::npos || kv < field)) {
        h.keyValues.emplace_back(unescaped(text.substr(0, kv)), unescaped(text.substr(kv + 2)));
        continue;
      }
      if (field == std::string::npos) fail("'" + text.substr(0, 60) + "' is neither \"field: value\" nor \"key:=value\"");
      std::string name = lower(trim(text.substr(0, field)));
      // Both spellings of the fields that have two (teem accepts both).
      static const std::map<std::string, std::string> kSynonyms{
          {"datafile", "data file"},   {"lineskip", "line skip"},     {"byteskip", "byte skip"},
          {"centerings", "centers"},   {"axismins", "axis mins"},     {"axismaxs", "axis maxs"},
          {"oldmin", "old min"},       {"oldmax", "old max"},         {"sampleunits", "sample units"}};
      if (const auto s = kSynonyms.find(name); s != kSynonyms.end()) name = s->second;
      if (fields.contains(name)) fail("the field '" + name + "' is given twice");
      fields[name] = trim(text.substr(field + 2));
      fieldLines[name] = lineNumber;
      // "data file: LIST" is followed by file names, not fields: say so here.
      if (name == "data file" && fields[name].rfind("LIST", 0) == 0)
        fail("'data file: LIST' names several data files; only one data file is read");
    }
    const std::uint64_t headerBytes = bytes;
    const auto get = [&](const std::string& name) -> std::optional<std::string> {
      const auto it = fields.find(name);
      if (it == fields.end()) return std::nullopt;
      line_ = fieldLines[name];
      return it->second;
    };
    const auto require = [&](const std::string& name) {
      auto v = get(name);
      if (!v) {
        line_ = 0;
        fail("the header has no '" + name + "' field (required)");
      }
      return *v;
    };

    const std::string typeText = require("type");
    const auto type = typeOf(typeText);
    if (!type) {
      if (lower(typeText) == "block") fail("has type 'block' (opaque records); only numbers are voxels");
      fail("has the unknown type '" + typeText.substr(0, 40) + "'");
    }
    h.type = type->canonical;
    h.typeSize = type->size;

    const std::int64_t dimension = integer(require("dimension"), "dimension");
    if (dimension < 1 || dimension > kMaxDimension)
      fail("has dimension " + std::to_string(dimension) + "; must be 1 to " + std::to_string(kMaxDimension));
    const auto sizeWords = words(require("sizes"));
    if (static_cast<std::int64_t>(sizeWords.size()) != dimension)
      fail("'sizes' has " + std::to_string(sizeWords.size()) + " numbers for dimension " + std::to_string(dimension));
    std::uint64_t count = 1;
    for (const auto& w : sizeWords) {
      const std::int64_t s = integer(w, "sizes");
      if (s < 1 || s > std::numeric_limits<std::int32_t>::max())
        fail("'sizes' has " + w + "; each size must be 1 to 2147483647");
      h.sizes.push_back(s);
      const auto next = io::checkedProduct({count, static_cast<std::uint64_t>(s)});
      if (!next || *next > (std::uint64_t{1} << 62)) fail("'sizes' " + fields["sizes"] + " make more than 2^62 voxels");
      count = *next;
    }

    const std::string encoding = lower(require("encoding"));
    if (encoding == "gzip" || encoding == "gz") {
      h.gzip = true;
    } else if (encoding != "raw") {
      fail("has encoding '" + encoding + "'; only raw and gzip are read (re-save it with one of those)");
    }
    if (const auto endian = get("endian")) {
      const std::string e = lower(*endian);
      if (e != "little" && e != "big") fail("'endian' is '" + *endian + "', not little or big");
      h.bigEndian = e == "big";
    } else if (h.typeSize > 1) {
      line_ = 0;
      fail("has no 'endian' field, which " + std::to_string(h.typeSize) + "-byte " + h.type + " data needs");
    }

    if (const auto space = get("space")) {
      const std::string s = lower(*space);
      if (s.ends_with("-time") || s == "rast" || s == "last" || s == "lpst" || s == "3d-right-handed-time" ||
          s == "3d-left-handed-time")
        fail("has space '" + *space + "' (with time as a 4th space axis); only 3D spaces are read");
      const auto canonical = spaceOf(*space);
      if (!canonical) fail("has the unknown space '" + space->substr(0, 40) + "'");
      h.space = *canonical;
      h.spaceDimension = 3;
    }
    if (const auto sd = get("space dimension")) {
      const std::int64_t d = integer(*sd, "space dimension");
      if (!h.space.empty()) fail("gives both 'space' and 'space dimension' (the format allows one)");
      if (d != 3) fail("has space dimension " + std::to_string(d) + "; only 3D spaces are read");
      h.spaceDimension = 3;
    }
    if (const auto dirs = get("space directions")) {
      if (h.spaceDimension == 0) fail("has 'space directions' but neither 'space' nor 'space dimension'");
      h.directions = directions(*dirs);
      if (static_cast<std::int64_t>(h.directions.size()) != dimension)
        fail("'space directions' has " + std::to_string(h.directions.size()) + " entries for dimension " +
             std::to_string(dimension));
    }
    if (const auto origin = get("space origin")) {
      if (h.spaceDimension == 0) fail("has 'space origin' but neither 'space' nor 'space dimension'");
      h.origin = vector(*origin, "space origin");
    }
    if (const auto kinds = get("kinds")) {
      h.kinds = words(lower(*kinds));
      if (static_cast<std::int64_t>(h.kinds.size()) != dimension)
        fail("'kinds' has " + std::to_string(h.kinds.size()) + " entries for dimension " + std::to_string(dimension));
    }
    const auto perAxis = [&](const std::string& name, std::vector<double>& out) {
      const auto v = get(name);
      if (!v) return;
      for (const auto& w : words(*v)) out.push_back(number(w, name));
      if (static_cast<std::int64_t>(out.size()) != dimension)
        fail("'" + name + "' has " + std::to_string(out.size()) + " numbers for dimension " + std::to_string(dimension));
    };
    perAxis("spacings", h.spacings);
    perAxis("axis mins", h.axisMins);
    if (!h.spacings.empty() && !h.directions.empty()) {
      // The format forbids both: they would say the spacing twice.
      for (std::size_t a = 0; a < h.spacings.size(); ++a)
        if (h.directions[a] && !std::isnan(h.spacings[a]))
          fail("gives both 'spacings' and 'space directions' for axis " + std::to_string(a));
    }
    if (const auto c = get("content")) h.content = *c;
    if (const auto skip = get("line skip")) {
      h.lineSkip = integer(*skip, "line skip");
      if (h.lineSkip < 0 || h.lineSkip > 1000000) fail("'line skip' is " + *skip + "; must be 0 to 1000000");
    }
    if (const auto skip = get("byte skip")) {
      h.byteSkip = integer(*skip, "byte skip");
      if (h.byteSkip < -1) fail("'byte skip' is " + *skip + "; must be -1 or more");
      if (h.byteSkip == -1 && h.gzip) fail("has 'byte skip: -1' with gzip encoding; -1 needs raw data");
    }
    if (const auto data = get("data file")) {
      const std::string name = *data;
      const auto w = words(name);
      if (!w.empty() && (w[0] == "LIST" || name.find('%') != std::string::npos))
        fail("'data file: " + name.substr(0, 60) + "' names several data files; only one data file is read");
      h.dataFile = io::referencedFile(path_, name, "data file");
      h.detached = true;
    } else {
      if (!blank) {
        line_ = 0;
        fail("the header ends without a blank line and names no 'data file': the voxels are missing");
      }
      h.dataFile = path_;
      h.dataOffset = headerBytes;
    }
    line_ = 0;
    return h;
  }

 private:
  std::filesystem::path path_;
  std::size_t line_ = 0;
};

}  // namespace

std::uint64_t NrrdHeader::voxelCount() const {
  std::uint64_t n = 1;
  for (auto s : sizes) n *= static_cast<std::uint64_t>(s);
  return n;
}

std::optional<std::string> NrrdHeader::keyValue(const std::string& key) const {
  for (const auto& [k, v] : keyValues)
    if (k == key) return v;
  return std::nullopt;
}

bool hasNrrdMagic(const std::string& head) {
  return head.size() >= 8 && head.compare(0, 7, "NRRD000") == 0 && head[7] >= '1' && head[7] <= '9';
}

NrrdHeader readNrrdHeader(const std::filesystem::path& path) { return HeaderParser(path).parse(); }

}  // namespace voxflow
