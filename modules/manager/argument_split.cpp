#include "argument_split.h"

#include <stdexcept>

namespace vtloc::manager {

std::vector<std::string> split_arguments(const std::string& text) {
  std::vector<std::string> out;
  std::string current;
  bool in_word = false;
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote == '\'') {
      if (c == '\'')
        quote = 0;
      else
        current += c;
      continue;
    }
    if (c == '\\') {
      if (i + 1 >= text.size()) throw std::invalid_argument("trailing backslash in parameters");
      current += text[++i];
      in_word = true;
      continue;
    }
    if (quote == '"') {
      if (c == '"')
        quote = 0;
      else
        current += c;
      continue;
    }
    if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (in_word) out.push_back(std::move(current));
      current.clear();
      in_word = false;
    } else {
      current += c;
      in_word = true;
    }
  }
  if (quote != 0)
    throw std::invalid_argument(std::string("unterminated ") + quote + " quote in parameters");
  if (in_word) out.push_back(std::move(current));
  return out;
}

}  // namespace vtloc::manager
