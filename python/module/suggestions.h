#pragma once
// "Did you mean": the known names closest to a misspelt one (processor
// types, properties, ports, options), for the messages that refuse it.
#include <string>
#include <vector>

namespace voxflow::python {

// The candidates within a few edits of `word` (letter case ignored; a
// swap of two neighbouring letters is one edit), closest first, at most
// three.
std::vector<std::string> closestNames(const std::string& word, const std::vector<std::string>& candidates);
// " (did you mean 'RayCaster'?)" / " (did you mean 'a' or 'b'?)", or "" when
// nothing is close.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace voxflow::python
