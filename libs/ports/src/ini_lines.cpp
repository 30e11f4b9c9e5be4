#include "ini_lines.h"

#include "vtloc/ports/ini_error.h"

namespace vtloc::ports {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

struct PhysicalLine {
  int line;
  std::string text;
};

// InputStream::readLine over the whole text (plus the "\n" fromConfig appends).
std::vector<PhysicalLine> physical_lines(std::string_view text) {
  std::vector<PhysicalLine> out;
  std::string cur;
  int line = 1;
  int start = 1;
  std::size_t backslashes = 0;  // pending run
  const auto flush_backslashes = [&](std::size_t n) {
    cur.append(n, '\\');
    backslashes = 0;
  };
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : '\n';
    if (c == '\\') {
      ++backslashes;
    } else if (c == '\n') {
      ++line;
      if (backslashes % 2 == 1) {
        flush_backslashes(backslashes - 1);  // continued: the last backslash and '\n' go
        continue;
      }
      flush_backslashes(backslashes);
      out.push_back({start, std::move(cur)});
      cur.clear();
      start = line;
    } else if (c != '\r' && c != '\0') {
      flush_backslashes(backslashes);
      cur += c;
    }
  }
  return out;
}

// BottleImpl::isComplete: no quote, '(' or '{' open, and no stray closer.
bool is_complete(std::string_view s) {
  bool quoted = false;
  bool escaped = false;
  int parens = 0;
  int braces = 0;
  for (const char c : s) {
    if (escaped) {
      escaped = false;
      continue;
    }
    if (c == '"') quoted = !quoted;
    if (!quoted) {
      parens += c == '(' ? 1 : c == ')' ? -1 : 0;
      braces += c == '{' ? 1 : c == '}' ? -1 : 0;
    }
    escaped = c == '\\';
  }
  return parens == 0 && braces == 0 && !quoted;
}

// fromConfig's comment cut: quotes toggle without escapes; `#` only after a blank or at 0.
std::string strip_comment(std::string s) {
  if (s.find("//") == std::string::npos && s.find('#') == std::string::npos) return s;
  bool quoted = false;
  bool after_blank = true;
  int slashes = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '"') quoted = !quoted;
    if (quoted) {
      slashes = 0;
      after_blank = false;
      continue;
    }
    if (c == '/') {
      if (++slashes == 2) return s.substr(0, i - 1);
    } else {
      slashes = 0;
      if (c == '#' && after_blank) return i == 0 ? std::string() : s.substr(0, i - 1);
    }
    after_blank = is_blank(c);
  }
  return s;
}

}  // namespace

std::vector<IniLine> ini_logical_lines(std::string_view text, const std::string& file,
                                       const IniLimits& limits,
                                       const std::function<void(int, const std::string&)>& warn) {
  const std::vector<PhysicalLine> physical = physical_lines(text);
  std::vector<IniLine> out;
  for (std::size_t i = 0; i < physical.size(); ++i) {
    IniLine l{physical[i].line, physical[i].text};
    struct Joined {
      std::size_t offset;  // where it starts in l.text
      int line;
      bool glued;    // no blank on either side of the join
      bool content;  // not blank, not itself a comment
    };
    std::vector<Joined> joined;
    while (!is_complete(l.text) && i + 1 < physical.size()) {
      const std::string& next = physical[++i].text;
      const std::size_t first = next.find_first_not_of(" \t");
      const bool content =
          first != std::string::npos && next[first] != '#' && next.compare(first, 2, "//") != 0;
      const bool glued =
          !l.text.empty() && !next.empty() && !is_blank(l.text.back()) && !is_blank(next[0]);
      joined.push_back({l.text.size(), physical[i].line, glued, content});
      l.text += next;
    }
    if (l.text.size() > limits.max_line_bytes) {
      throw ConfigError(file, l.line,
                        "line longer than " + std::to_string(limits.max_line_bytes) + " bytes");
    }
    l.text = strip_comment(std::move(l.text));
    // Warned only where the meaning is touched: a comment that spans lines is harmless.
    for (const Joined& j : joined) {
      if (j.offset < l.text.size() && j.glued) {
        warn(j.line, "line " + std::to_string(j.line) +
                         " continues an open quote or bracket and is joined WITHOUT a separator, "
                         "as YARP joins it: '" +
                         l.text.substr(j.offset - std::min<std::size_t>(j.offset, 8),
                                       std::min<std::size_t>(j.offset, 8)) +
                         "' + '" + l.text.substr(j.offset, 8) + "'");
      } else if (j.offset >= l.text.size() && j.content) {
        warn(l.line, "a comment cuts this line, continued (an open quote or bracket) onto line " +
                         std::to_string(j.line) + ": YARP drops line " + std::to_string(j.line));
        break;
      }
    }
    if (!is_complete(l.text)) {
      warn(l.line,
           "a quote or bracket is left open (or a ')' / '}' has no opening one): YARP "
           "joins every later line into this one");
    }
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace vtloc::ports
