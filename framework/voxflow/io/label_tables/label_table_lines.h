#pragma once
// What the label-table parsers share: the lines of a file with their
// numbers, the words of a line (double-quoted words may hold spaces), and
// numbers checked for range, each failure "<file>:<line>: <what>".
#include <cstdint>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "voxflow/data/label_table.h"

namespace voxflow::label_tables {

struct TextLine {
  std::size_t number = 0;  // 1-based
  std::string text;        // without '\r' and '\n'
};

// Every line of `text`.
std::vector<TextLine> linesOf(const std::string& text);

// Whether a line is blank or a '#' comment.
bool isCommentOrBlank(const std::string& line);

class LineParser {
 public:
  LineParser(const std::filesystem::path& path, const TextLine& line) : path_(path), line_(line) {}
  [[noreturn]] void fail(const std::string& what) const;
  // Whitespace-separated words; "a b" in double quotes is one word (quotes removed).
  std::vector<std::string> words() const;
  // A whole number in [lo, hi]; `what` names it ("the value", "red").
  std::int64_t integer(const std::string& word, std::int64_t lo, std::int64_t hi, const std::string& what) const;
  // A number in [lo, hi].
  double number(const std::string& word, double lo, double hi, const std::string& what) const;

 private:
  const std::filesystem::path& path_;
  const TextLine& line_;
};

// Collects labels, refusing a value named twice (with both lines).
class LabelCollector {
 public:
  explicit LabelCollector(const std::filesystem::path& path) : path_(path) {}
  void add(const LineParser& at, std::size_t line, Label label);
  LabelTable table() const;

 private:
  const std::filesystem::path& path_;
  std::vector<Label> labels_;
  std::vector<std::size_t> lines_;
  std::unordered_map<std::uint32_t, std::size_t> index_;  // value -> position
};

// The parsers of label_table_file.h, one per format.
LabelTable parseSlicerColorTable(const std::filesystem::path& path, const std::string& text);
LabelTable parseSlicerCsv(const std::filesystem::path& path, const std::string& text);
LabelTable parseItkSnapLabels(const std::filesystem::path& path, const std::string& text);
LabelTable parseFreeSurferLut(const std::filesystem::path& path, const std::string& text);

}  // namespace voxflow::label_tables
