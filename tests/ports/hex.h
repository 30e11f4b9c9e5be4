#pragma once
// Test helper: bytes from the hex notation used in the protocol reference ("59 41 0A ...").
#include <cctype>
#include <string>
#include <string_view>

namespace vtloc::ports::test {

inline std::string hex(std::string_view h) {
  std::string out;
  int nibble = -1;
  for (char c : h) {
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    int v = std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : (std::tolower(c) - 'a' + 10);
    if (nibble < 0) {
      nibble = v;
    } else {
      out.push_back(static_cast<char>(nibble * 16 + v));
      nibble = -1;
    }
  }
  return out;
}

inline std::string to_hex(std::string_view bytes) {
  static const char* digits = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : bytes) {
    if (!out.empty()) out.push_back(' ');
    out.push_back(digits[c >> 4]);
    out.push_back(digits[c & 15]);
  }
  return out;
}

}  // namespace vtloc::ports::test
