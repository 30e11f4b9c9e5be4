#pragma once
// "Did you mean" support for configuration errors: the closest known name to a misspelt one.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace vtloc::ports {

// Levenshtein distance (insert, delete, substitute; case-sensitive).
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word`, or "" when none is close enough to be a plausible typo
// (distance at most max(1, |word| / 3), or a case-insensitive exact match).
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

// "; did you mean 'x'?" or "" when closestMatch finds nothing.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace vtloc::ports
