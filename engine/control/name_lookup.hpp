// "Did you mean ...?" for names typed by people: controller names in scenarios, parameter names in
// [control.params] and GUI scripts. Plain Levenshtein distance; the lists are short.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace divesim::control {

// Edit distance (insertions, deletions, substitutions), case-sensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `name`; empty when there are no candidates.
std::string closest_name(std::string_view name, std::span<const std::string> candidates);

}  // namespace divesim::control
