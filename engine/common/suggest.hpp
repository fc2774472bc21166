// "Did you mean ...?" for unknown keys and names: the closest candidate by edit distance.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace divesim::common {

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to word, if it is close enough to be a plausible typo: distance at most
// max(2, word.size() / 3), and less than the length of the longer of the two (so a one-letter word
// gets no suggestion of another letter). Ties go to the first candidate in the list.
std::optional<std::string> closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace divesim::common
