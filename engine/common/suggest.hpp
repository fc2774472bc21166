// "Did you mean ...?" for names typed by people: keys and sections of input files, controller and
// parameter names, scenario names on the command line. The one rule and the one wording for all.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace divesim::common {

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to word, if it is close enough to be a plausible typo: distance at most
// max(2, word.size() / 3), and less than the length of the longer of the two (so a one-letter word
// gets no suggestion of another letter). Ties go to the first candidate in the list.
std::optional<std::string> closest_match(std::string_view word, std::span<const std::string> candidates);

// "; did you mean 'NAME'?": the wording of every suggestion, to append to a message that names the
// unknown word.
std::string suggestion(std::string_view name);

// suggestion() of the closest candidate; empty when no candidate is close enough.
std::string did_you_mean(std::string_view word, std::span<const std::string> candidates);

}  // namespace divesim::common
