#pragma once
// "Did you mean" support for configuration errors: the closest known name to a misspelt one.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace vtloc::ports {

// Levenshtein distance (insert, delete, substitute; case-sensitive).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, or "" when none is close enough to be a plausible typo
// (distance at most max(1, |word| / 3), or a case-insensitive exact match).
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

// "; did you mean 'x'?" or "" when closest_match finds nothing.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace vtloc::ports
