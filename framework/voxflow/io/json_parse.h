#pragma once
// Parsing JSON from outside the program with a bound on nesting depth.
// nlohmann's parser is iterative, but what it returns is copied, compared,
// dumped and destroyed recursively, one stack frame or more per level: a
// 0.6 MB workspace whose "editor" object nests 100,000 levels overflowed the
// stack far from the parser. Everything read from a file or a command line
// (workspaces, --set values, the editor's state files and scripts) is parsed
// here; code that builds JSON itself never gets deeper than it builds.
#include <cstddef>
#include <string_view>

#include <nlohmann/json.hpp>

namespace voxflow {

// Far more than any workspace needs (they nest about 6 levels) and far less
// than what overflows a stack, also under AddressSanitizer.
inline constexpr std::size_t kMaxJsonDepth = 512;

// Like nlohmann::json::parse(text): throws nlohmann::json::parse_error for
// malformed text, and for text nested deeper than maxDepth (its byte() is
// where the limit was passed).
nlohmann::json parseJson(std::string_view text, std::size_t maxDepth = kMaxJsonDepth);
// Like nlohmann::json::parse(text, nullptr, false): a discarded value
// (is_discarded()) on any problem, never an exception.
nlohmann::json parseJsonOrDiscarded(std::string_view text, std::size_t maxDepth = kMaxJsonDepth);

// The offset of the byte that opens the (maxDepth+1)-th nested array or
// object, or npos when `text` nests no deeper than maxDepth. Strings are
// skipped, escapes included.
std::size_t findExcessNesting(std::string_view text, std::size_t maxDepth);

}  // namespace voxflow
