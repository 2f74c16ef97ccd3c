#include "medical_io/nrrd/slicer_segmentation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>


namespace voxflow {
namespace {

std::vector<std::string> splitOn(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = s.find(sep, start);
    out.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) break;
    start = at + 1;
  }
  return out;
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

}  // namespace

std::string terminologyTypeOf(const std::string& tags) {
  for (const std::string& tag : splitOn(tags, '|')) {
    const std::string key = "TerminologyEntry:";
    if (tag.rfind(key, 0) != 0) continue;
    // context name ~ category ~ type ~ type modifier ~ anatomic context ~
    // anatomic region ~ region modifier; each code "scheme^value^meaning".
    const auto parts = splitOn(tag.substr(key.size()), '~');
    if (parts.size() < 3) return {};
    const std::string& type = parts[2];
    return type.find_first_not_of('^') == std::string::npos ? std::string() : type;
  }
  return {};
}

std::vector<SlicerSegment> readSlicerSegments(const std::filesystem::path& path, const NrrdHeader& h, int layers) {
  // Segment<N>_<Field> -> value, by N.
  std::map<int, std::map<std::string, std::string>> byIndex;
  for (const auto& [key, value] : h.keyValues) {
    if (key.rfind("Segment", 0) != 0) continue;
    const std::size_t underscore = key.find('_');
    if (underscore == std::string::npos || underscore == 7) continue;  // Segmentation_*: the whole file's
    int n = 0;
    const auto r = std::from_chars(key.data() + 7, key.data() + underscore, n);
    if (r.ec != std::errc() || r.ptr != key.data() + underscore || n < 0) continue;
    byIndex[n][key.substr(underscore + 1)] = value;
  }
  const auto fail = [&](int n, const std::string& what) {
    throw std::runtime_error(path.string() + ": Segment" + std::to_string(n) + "_" + what);
  };
  // Before Slicer 4.11 there were no label values and no layers: each
  // segment was a layer of its own, set to 1.
  bool oldFormat = !byIndex.empty();
  for (const auto& [n, f] : byIndex) oldFormat = oldFormat && !f.contains("LabelValue") && !f.contains("Layer");
  std::vector<SlicerSegment> out;
  int position = 0;
  for (const auto& entry : byIndex) {
    // Plain names, not a structured binding: the lambdas below capture them.
    const int n = entry.first;
    const auto& f = entry.second;
    SlicerSegment s;
    s.index = n;
    const auto get = [&](const std::string& field) {
      const auto it = f.find(field);
      return it == f.end() ? std::string() : it->second;
    };
    const auto integer = [&](const std::string& field, long long fallback) -> long long {
      const std::string text = get(field);
      if (text.empty()) return fallback;
      long long v = 0;
      const auto w = words(text);
      const auto r = w.size() == 1 ? std::from_chars(w[0].data(), w[0].data() + w[0].size(), v)
                                   : std::from_chars_result{text.data(), std::errc::invalid_argument};
      if (r.ec != std::errc() || r.ptr != w[0].data() + w[0].size())
        fail(n, field + " is '" + text.substr(0, 40) + "', not a whole number");
      return v;
    };
    s.id = get("ID");
    s.label.name = get("Name").empty() ? (s.id.empty() ? "Segment " + std::to_string(n) : s.id) : get("Name");
    const long long value = integer("LabelValue", 1);
    if (value < 1 || value > 4294967295LL)
      fail(n, "LabelValue is " + std::to_string(value) + " ('" + s.label.name +
                  "'); must be 1 to 4294967295 (0 is background)");
    s.label.value = static_cast<std::uint32_t>(value);
    const long long layer = integer("Layer", oldFormat ? position : 0);
    if (layer < 0 || layer >= layers)
      fail(n, "Layer is " + std::to_string(layer) + " ('" + s.label.name + "') but the file holds " +
                  std::to_string(layers) + (layers == 1 ? " layer" : " layers"));
    s.label.layer = static_cast<int>(layer);
    const std::string color = get("Color");
    if (color.empty()) {
      s.label.color = LabelTable::defaultColor(s.label.value);
    } else {
      const auto c = words(color);
      if (c.size() != 3 && c.size() != 4) fail(n, "Color is '" + color.substr(0, 60) + "'; must be 'r g b' in 0..1");
      for (std::size_t i = 0; i < c.size(); ++i) {
        double v = 0;
        const auto r = std::from_chars(c[i].data(), c[i].data() + c[i].size(), v);
        if (r.ec != std::errc() || r.ptr != c[i].data() + c[i].size() || !(v >= 0.0 && v <= 1.0))
          fail(n, "Color is '" + color.substr(0, 60) + "'; each component must be a number in 0..1");
        s.label.color[static_cast<int>(i)] = static_cast<float>(v);
      }
    }
    if (const std::string extent = get("Extent"); !extent.empty()) {
      for (const auto& w : words(extent)) {
        int v = 0;
        const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
        if (r.ec != std::errc() || r.ptr != w.data() + w.size())
          fail(n, "Extent is '" + extent.substr(0, 60) + "', not 6 whole numbers");
        s.extent.push_back(v);
      }
      if (s.extent.size() != 6) fail(n, "Extent is '" + extent.substr(0, 60) + "', not 6 whole numbers");
    }
    s.tags = get("Tags");
    s.label.terminology = terminologyTypeOf(s.tags);
    out.push_back(std::move(s));
    ++position;
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t j = i + 1; j < out.size(); ++j)
      if (out[i].label.layer == out[j].label.layer && out[i].label.value == out[j].label.value)
        throw std::runtime_error(path.string() + ": segments '" + out[i].label.name + "' (Segment" +
                                 std::to_string(out[i].index) + ") and '" + out[j].label.name + "' (Segment" +
                                 std::to_string(out[j].index) + ") have the same label value " +
                                 std::to_string(out[i].label.value) + " in layer " +
                                 std::to_string(out[i].label.layer) + "; they cannot be told apart");
  return out;
}

nlohmann::json segmentsJson(const std::vector<SlicerSegment>& segments) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : segments) {
    const glm::vec4& c = s.label.color;
    nlohmann::json j{{"index", s.index},
                     {"id", s.id},
                     {"name", s.label.name},
                     {"value", s.label.value},
                     {"layer", s.label.layer},
                     {"color", {c.r, c.g, c.b, c.a}}};
    if (!s.extent.empty()) j["extent"] = s.extent;
    if (!s.label.terminology.empty()) j["terminology"] = s.label.terminology;
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace voxflow
