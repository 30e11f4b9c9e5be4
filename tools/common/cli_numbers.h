#pragma once
// Number arguments of the command-line tools: finite numbers, comma-separated lists of an exact
// length and bounded integers, each refused with a message naming the flag and the text given.
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtloc::cli {

inline double parse_double(const std::string& flag, const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument(flag + ": '" + s + "' is not a finite number");
  return v;
}

inline std::vector<double> parse_list(const std::string& flag, const std::string& s,
                                      std::size_t n) {
  std::vector<double> v;
  std::stringstream ss(s);
  for (std::string tok; std::getline(ss, tok, ',');) v.push_back(parse_double(flag, tok));
  if (v.size() != n || (!s.empty() && s.back() == ','))
    throw std::invalid_argument(flag + ": expected " + std::to_string(n) +
                                " comma-separated numbers, got '" + s + "'");
  return v;
}

inline long long parse_integer(const std::string& flag, const std::string& s, long long lo,
                               long long hi) {
  const double v = parse_double(flag, s);
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
    throw std::invalid_argument(flag + " must be an integer in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got '" + s + "'");
  return static_cast<long long>(v);
}

}  // namespace vtloc::cli
