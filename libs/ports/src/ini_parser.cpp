#include "vtloc/ports/ini_parser.h"

#include <cstdlib>
#include <vector>

#include "ini_read_file.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/ini_error.h"

namespace vtloc::ports {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

struct LogicalLine {
  int line;  // physical line where it starts
  std::string text;
};

// Joins physical lines while a bracket or quote is open and removes comments.
std::vector<LogicalLine> logical_lines(std::string_view text, const std::string& file,
                                       const IniLimits& limits) {
  std::vector<LogicalLine> out;
  std::string cur;
  int line = 1;
  int start = 1;
  std::size_t depth = 0;
  bool in_quote = false;
  bool escape = false;
  auto append = [&](char c) {
    if (cur.empty() && !is_blank(c)) start = line;
    if (cur.size() >= limits.max_line_bytes) {
      throw ConfigError(file, start,
                        "line longer than " + std::to_string(limits.max_line_bytes) + " bytes");
    }
    if (!cur.empty() || !is_blank(c)) cur += c;
  };
  auto emit = [&] {
    const std::string_view t = trim(cur);
    if (!t.empty()) out.push_back({start, std::string(t)});
    cur.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (escape) {
      escape = false;
      append(c);
      continue;
    }
    if (c == '\\') {
      escape = true;
      append(c);
      continue;
    }
    if (in_quote) {
      if (c == '"') in_quote = false;
      append(c);
      continue;
    }
    if (c == '"') {
      in_quote = true;
      append(c);
      continue;
    }
    const bool slash_comment = c == '/' && i + 1 < text.size() && text[i + 1] == '/';
    const bool hash_comment = c == '#' && (cur.empty() || is_blank(cur.back()));
    if (slash_comment || hash_comment) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '(' || c == '{') {
      if (++depth > limits.max_depth) {
        throw ConfigError(file, line,
                          "lists nested deeper than " + std::to_string(limits.max_depth));
      }
    } else if ((c == ')' || c == '}') && depth > 0) {
      --depth;
    }
    if (c == '\n') {
      if (depth == 0) {
        emit();
      } else {
        append(' ');
      }
      continue;
    }
    if (c == '\r') continue;
    append(c);
  }
  if (in_quote) throw ConfigError(file, start, "unterminated quoted string");
  if (depth > 0) throw ConfigError(file, start, "unbalanced '(' or '{' (missing closing bracket)");
  emit();
  return out;
}

std::vector<std::string> header_tokens(std::string_view inner) {
  std::vector<std::string> tokens;
  std::size_t i = 0;
  while (i < inner.size()) {
    while (i < inner.size() && is_blank(inner[i])) ++i;
    if (i >= inner.size()) break;
    std::string token;
    if (inner[i] == '"') {
      const std::size_t close = inner.find('"', i + 1);
      const std::size_t end = close == std::string_view::npos ? inner.size() : close;
      token = std::string(inner.substr(i + 1, end - i - 1));
      i = end + 1;
    } else {
      while (i < inner.size() && !is_blank(inner[i])) token += inner[i++];
    }
    tokens.push_back(std::move(token));
  }
  return tokens;
}

bool is_var_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

std::string value_text(const IniEntry& e) {
  if (e.values.size() == 1 && e.values.get(0).isString()) return e.values.get(0).asString();
  return e.values.toString();
}

class Parser {
 public:
  Parser(const IniParseOptions& options, int depth) : options_(options), depth_(depth) {}

  IniProperty parse(std::string_view text, const std::string& file) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark
    file_ = file;
    const auto parent = std::filesystem::path(file).parent_path();
    dir_ = parent.empty() ? std::string(".") : parent.string();
    IniProperty top;
    IniProperty* current = &top;
    for (const auto& l : logical_lines(text, file, options_.limits)) {
      line_ = l.line;
      if (l.text.front() == '[') {
        current = header(top, l.text);
      } else {
        key_line(*current, expand(l.text, top, *current));
      }
    }
    return top;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw ConfigError(file_, line_, problem);
  }

  IniOrigin here() const { return {file_, line_}; }

  std::string lookup_var(const std::string& name, const IniProperty& top,
                         const IniProperty& current) const {
    if (const char* env = std::getenv(name.c_str())) return env;
    if (name == "CONFIG_PATH") return dir_;
    if (const IniEntry* e = current.lookup(name); e && !e->group) return value_text(*e);
    if (const IniEntry* e = top.lookup(name); e && !e->group) return value_text(*e);
    fail("undefined variable '$" + name + "' (not in the environment nor defined above)");
  }

  std::string expand(std::string_view s, const IniProperty& top, const IniProperty& current) const {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '\\' && i + 1 < s.size()) {
        out += s.substr(i, 2);
        ++i;
        continue;
      }
      if (s[i] != '$' || i + 1 >= s.size()) {
        out += s[i];
        continue;
      }
      std::string name;
      std::size_t end;
      if (s[i + 1] == '{' || s[i + 1] == '(') {
        const char close = s[i + 1] == '{' ? '}' : ')';
        end = s.find(close, i + 2);
        if (end == std::string_view::npos) fail("unterminated variable reference");
        name = std::string(s.substr(i + 2, end - i - 2));
      } else {
        end = i + 1;
        while (end < s.size() && is_var_char(s[end])) name += s[end++];
        --end;
      }
      if (name.empty()) {
        out += '$';  // a lone '$' is literal
        continue;
      }
      out += lookup_var(name, top, current);
      i = end;
    }
    return out;
  }

  void key_line(IniProperty& current, std::string_view text) {
    std::size_t k = 0;
    while (k < text.size() && !is_blank(text[k]) && text[k] != '=') ++k;
    const std::string key(text.substr(0, k));
    if (key.empty() || std::string_view("(){}\"[]").find(key.front()) != std::string_view::npos) {
      fail("expected `key value...` or `[group]`, found '" + std::string(text.substr(0, 40)) + "'");
    }
    std::string_view rest = trim(text.substr(k));
    if (!rest.empty() && rest.front() == '=') rest = trim(rest.substr(1));
    BottleLimits limits;
    limits.max_depth = options_.limits.max_depth;
    Bottle values;
    try {
      values = Bottle::fromString(rest, default_dialect(), limits);
    } catch (const ParseError& e) {
      fail("bad value for key '" + key + "': " + e.what());
    }
    current.put(key, std::move(values), here());
  }

  std::string find_include(const std::string& context, const std::string& name) const {
    std::error_code ec;
    if (context.empty()) {
      const std::filesystem::path p(name);
      if (p.is_absolute() && std::filesystem::is_regular_file(p, ec)) return name;
      const auto beside = std::filesystem::path(dir_) / p;
      if (!p.is_absolute() && std::filesystem::is_regular_file(beside, ec)) return beside.string();
    }
    if (options_.resolve) {
      std::string found = options_.resolve(context, name);
      if (!found.empty()) return found;
    }
    fail("cannot find included file '" + name + "'" +
         (context.empty() ? " (looked next to " + file_ + " and in the search path)"
                          : " in context '" + context + "'"));
  }

  IniProperty include_file(const std::string& context, const std::string& name) const {
    if (depth_ + 1 > options_.limits.max_include_depth) {
      fail("includes nested deeper than " + std::to_string(options_.limits.max_include_depth) +
           " levels (an include cycle?)");
    }
    return Parser(options_, depth_ + 1).parse_file(find_include(context, name));
  }

 public:
  IniProperty parse_file(const std::string& path) {
    return parse(read_config_file(path, options_.limits.max_file_bytes), path);
  }

 private:
  void append_to_list(IniProperty& top, const std::string& type, const std::string& name) {
    Bottle list;
    if (const IniEntry* e = top.lookup(type)) {
      if (e->group) fail("[" + type + " " + name + "]: '" + type + "' is already a group");
      list = e->values;
    }
    list.addString(name);
    top.put(type, std::move(list), here());
  }

  IniProperty* header(IniProperty& top, std::string_view text) {
    if (text.back() != ']') {
      fail(text.find(']') == std::string_view::npos ? "section header without closing ']'"
                                                    : "text after ']' in a section header");
    }
    const std::string inner = expand(text.substr(1, text.size() - 2), top, top);
    const std::vector<std::string> t = header_tokens(inner);
    if (t.empty()) fail("empty section header []");
    if (t[0] == "include" && t.size() >= 2 && t.size() <= 4) {
      IniProperty sub = include_file("", t.back());
      if (t.size() == 2) {
        top.merge(sub);
      } else {
        const std::string& section = t[t.size() - 2];
        if (t.size() == 4) append_to_list(top, t[1], section);
        top.group(section, here()).merge(sub);
      }
      return &top;
    }
    if (t[0] == "import" && t.size() == 3) {
      top.merge(include_file(t[1], t[2]));
      return &top;
    }
    if (t[0] == "include" || t[0] == "import") {
      fail(
          "expected [include FILE], [include SECTION FILE], [include TYPE SECTION FILE] or "
          "[import CONTEXT FILE]");
    }
    if (t.size() == 1) return &top.group(t[0], here());
    if (t.size() == 2) {
      append_to_list(top, t[0], t[1]);
      return &top.group(t[1], here());
    }
    fail("section header with more than two words: [" + inner + "]");
  }

  const IniParseOptions& options_;
  int depth_;
  std::string file_;
  std::string dir_;
  int line_ = 0;
};

}  // namespace

IniProperty parse_ini_text(std::string_view text, const std::string& file,
                           const IniParseOptions& options) {
  if (text.size() > options.limits.max_file_bytes) {
    throw ConfigError(
        file, 0, "file larger than " + std::to_string(options.limits.max_file_bytes) + " bytes");
  }
  return Parser(options, 0).parse(text, file);
}

IniProperty parse_ini_file(const std::filesystem::path& file, const IniParseOptions& options) {
  return Parser(options, 0).parse_file(file.string());
}

}  // namespace vtloc::ports
