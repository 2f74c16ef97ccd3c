#include "voxflow/io/label_tables/label_table_lines.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace voxflow::label_tables {

std::vector<TextLine> linesOf(const std::string& text) {
  std::vector<TextLine> out;
  std::size_t start = 0, number = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back({++number, std::move(line)});
    start = end + 1;
  }
  return out;
}

bool isCommentOrBlank(const std::string& line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

void LineParser::fail(const std::string& what) const {
  throw std::runtime_error(path_.string() + ":" + std::to_string(line_.number) + ": " + what);
}

std::vector<std::string> LineParser::words() const {
  std::vector<std::string> out;
  const std::string& s = line_.text;
  std::size_t i = 0;
  while (i < s.size()) {
    if (std::isspace(static_cast<unsigned char>(s[i]))) {
      ++i;
    } else if (s[i] == '"') {
      const std::size_t close = s.find('"', i + 1);
      if (close == std::string::npos) fail("a quoted name has no closing '\"'");
      out.push_back(s.substr(i + 1, close - i - 1));
      i = close + 1;
    } else {
      std::size_t e = i;
      while (e < s.size() && !std::isspace(static_cast<unsigned char>(s[e]))) ++e;
      out.push_back(s.substr(i, e - i));
      i = e;
    }
  }
  return out;
}

std::int64_t LineParser::integer(const std::string& word, std::int64_t lo, std::int64_t hi,
                                 const std::string& what) const {
  std::int64_t v = 0;
  const auto r = std::from_chars(word.data(), word.data() + word.size(), v);
  if (r.ec != std::errc() || r.ptr != word.data() + word.size() || word.empty())
    fail(what + " is '" + word.substr(0, 40) + "', not a whole number");
  if (v < lo || v > hi)
    fail(what + " is " + word + "; must be " + std::to_string(lo) + " to " + std::to_string(hi));
  return v;
}

double LineParser::number(const std::string& word, double lo, double hi, const std::string& what) const {
  double v = 0;
  const auto r = std::from_chars(word.data(), word.data() + word.size(), v);
  if (r.ec != std::errc() || r.ptr != word.data() + word.size() || word.empty() || !std::isfinite(v))
    fail(what + " is '" + word.substr(0, 40) + "', not a number");
  if (v < lo || v > hi) fail(what + " is " + word + "; must be in " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

void LabelCollector::add(const LineParser& at, std::size_t line, Label label) {
  if (const auto seen = index_.find(label.value); seen != index_.end())
    at.fail("value " + std::to_string(label.value) + " ('" + label.name + "') is named already on line " +
            std::to_string(lines_[seen->second]) + " ('" + labels_[seen->second].name + "')");
  index_[label.value] = labels_.size();
  labels_.push_back(std::move(label));
  lines_.push_back(line);
}

LabelTable LabelCollector::table() const {
  if (labels_.empty()) throw std::runtime_error(path_.string() + ": names no labels (an empty label table)");
  return LabelTable(labels_);
}

}  // namespace voxflow::label_tables
