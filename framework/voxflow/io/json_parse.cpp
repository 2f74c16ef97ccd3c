#include "voxflow/io/json_parse.h"

#include <string>

namespace voxflow {

std::size_t findExcessNesting(std::string_view text, std::size_t maxDepth) {
  // A scan before the parse, not a parser callback: it is linear, needs no
  // memory and knows the byte where the limit is passed.
  std::size_t depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') ++i;  // the escaped character cannot end the string
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > maxDepth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

nlohmann::json parseJson(std::string_view text, std::size_t maxDepth) {
  if (auto at = findExcessNesting(text, maxDepth); at != std::string_view::npos)
    throw nlohmann::json::parse_error::create(
        101, at + 1, "arrays and objects nest deeper than " + std::to_string(maxDepth) + " levels", nullptr);
  return nlohmann::json::parse(text);
}

nlohmann::json parseJsonOrDiscarded(std::string_view text, std::size_t maxDepth) {
  if (findExcessNesting(text, maxDepth) != std::string_view::npos) return nlohmann::json(nlohmann::json::value_t::discarded);
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

}  // namespace voxflow
