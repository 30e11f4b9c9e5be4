#pragma once
// A module's <parameters> text as an argument vector.
#include <string>
#include <vector>

namespace vtloc::manager {

/// Splits like a shell would (whitespace, '...' and "..." quotes, backslash escapes outside
/// single quotes), without any expansion. Throws std::invalid_argument on an open quote.
std::vector<std::string> split_arguments(const std::string& text);

}  // namespace vtloc::manager
