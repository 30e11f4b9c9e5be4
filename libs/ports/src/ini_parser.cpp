#include "vtloc/ports/ini_parser.h"

#include <cstdlib>
#include <vector>

#include "ini_lines.h"
#include "ini_read_file.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/ini_error.h"
#include "vtloc/ports/log.h"

namespace vtloc::ports {
namespace {

bool is_var_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// YARP's Value::toString: a string as it is, a list's items without the brackets.
std::string plain_text(const Value& v) {
  if (v.isString()) return v.asString();
  if (const Bottle* list = v.asList()) return list->toString();
  return v.toString();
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
    const auto warn_at = [this](int line, const std::string& message) {
      line_ = line;
      warn(message);
    };
    for (const auto& l : ini_logical_lines(text, file, options_.limits, warn_at)) {
      line_ = l.line;
      const std::string expanded = expand(l.text, top);
      // Only a '[' in column 0 starts a header, as in YARP (an indented one is a key line).
      if (!expanded.empty() && expanded[0] == '[' && expanded.find(']') != std::string::npos) {
        current = header(top, expanded);
      } else {
        key_line(*current, expanded, current != &top);
      }
    }
    return top;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw ConfigError(file_, line_, problem);
  }

  void warn(const std::string& problem) const {
    const std::string message = ConfigError(file_, line_, problem).what();
    if (options_.warn) {
      options_.warn(message);
    } else {
      log_warn(message);
    }
  }

  IniOrigin here() const { return {file_, line_}; }

  // Property::expand's lookup: the environment (an empty variable counts as unset), the
  // search path (CONFIG_PATH), then the top-level keys read so far (a group's keys are not
  // visible, not even inside the group), then __YARP__; else empty.
  std::string lookup_var(const std::string& name, const IniProperty& top) const {
    const char* env = std::getenv(name.c_str());
    if (env != nullptr && *env != '\0') return env;
    if (name == "CONFIG_PATH") return dir_;
    if (const IniEntry* e = top.lookup(name)) {
      const Bottle b = IniProperty::entry_bottle(*e);
      if (b.size() > 1) {
        const std::string text = plain_text(b.get(1));
        if (!text.empty()) return text;
      }
    }
    if (name == "__YARP__") return "1";
    if (name.empty()) {
      warn(
          "a '$' not followed by a variable name is dropped (as YARP drops it); write \\$ for "
          "a dollar");
    } else {
      warn("undefined variable '$" + name + "' expands to nothing (as in YARP)");
    }
    return {};
  }

  // Property::expand: $NAME, ${NAME}, $(NAME); a backslash keeps the next character (both stay
  // in the text, for the Bottle parser); backslashes in a value are doubled.
  std::string expand(std::string_view s, const IniProperty& top) const {
    if (s.find('$') == std::string_view::npos) return std::string(s);
    std::string out;
    std::string name;
    bool in_var = false;
    bool braced = false;
    bool escaped = false;
    for (std::size_t i = 0; i <= s.size(); ++i) {
      const char c = i < s.size() ? s[i] : '\0';
      if (escaped) {
        escaped = false;
        if (in_var) {
          if (c != '\0') name += c;
        } else {
          out += '\\';
          if (c != '\0') out += c;
        }
        continue;
      }
      if (c == '\\') {
        escaped = true;
        continue;
      }
      if (in_var) {
        if (is_var_char(c)) {
          name += c;
          continue;
        }
        if ((c == '(' || c == '{') && name.empty()) {
          braced = true;
          continue;
        }
        in_var = false;
        for (const char v : lookup_var(name, top)) {
          out += v;
          if (v == '\\') out += v;
        }
        name.clear();
        if (braced && (c == ')' || c == '}')) continue;
      }
      if (c == '$') {
        in_var = true;
        braced = false;
      } else if (c != '\0') {
        out += c;
      }
    }
    return out;
  }

  // A `key values...` line: the whole line is YARP Bottle text and its first item is the key,
  // so `k=v` is the key "k=v" with no value; a second item "=" is dropped (`k = v`).
  void key_line(IniProperty& current, const std::string& text, bool in_group) {
    BottleLimits limits;
    limits.max_depth = options_.limits.max_depth;
    std::string dropped;
    Bottle items;
    try {
      items = Bottle::fromStringAsYarp(text, dropped, limits);
    } catch (const ParseError& e) {
      fail(std::string("bad line: ") + e.what());
    }
    if (!dropped.empty()) warn("YARP drops " + dropped + " from this line; so does vtloc");
    if (items.size() == 0) return;
    const std::string key = plain_text(items.get(0));
    Bottle values = items.tail();
    if (values.size() > 0 && values.get(0).isString() && values.get(0).asString() == "=") {
      values = values.tail();
    }
    if (key.find('=') != std::string::npos) {
      warn("'" + key +
           "' is one key with no value in YARP (an '=' needs blanks around it: "
           "`k = v`)");
    } else if (values.size() > 0 && values.get(0).isString() &&
               values.get(0).asString().starts_with("=")) {
      warn("the value of '" + key + "' starts with '=' in YARP (an '=' needs blanks around it)");
    }
    if (in_group) {
      if (const IniEntry* first = current.lookup(key)) {
        warn("'" + key + "' repeated in a group: the first, from line " +
             std::to_string(first->origin.line) + ", wins (YARP's findGroup finds the first)");
        return;
      }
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

  // `[...]` in column 0 (fromConfig): text after the first ']' is ignored. Without a blank
  // inside, the whole text is the group name; with one, it is Bottle text: include, import,
  // `[TYPE NAME]`, or (any other count) a group named by the whole text, blanks and all.
  // `[]` goes back to the top level.
  IniProperty* header(IniProperty& top, const std::string& text) {
    const std::size_t stop = text.find(']');
    if (text.find_first_not_of(" \t", stop + 1) != std::string::npos) {
      warn("text after ']' is ignored (as YARP ignores it): '" + text.substr(stop + 1) + "'");
    }
    const std::string inner = text.substr(1, stop - 1);
    if (inner.empty()) return &top;
    if (inner.find(' ') == std::string::npos) return &top.group(inner, here());
    std::string dropped;
    const Bottle words = Bottle::fromStringAsYarp(inner, dropped);
    std::vector<std::string> t;
    for (std::size_t k = 0; k < words.size(); ++k) t.push_back(plain_text(words.get(k)));
    if (t.size() >= 2 && t[0] == "include" && t.size() <= 4) {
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
    if (t.size() == 3 && t[0] == "import") {
      top.merge(include_file(t[1], t[2]));
      return &top;
    }
    if (t.size() >= 2 && (t[0] == "include" || t[0] == "import")) {
      fail(
          "expected [include FILE], [include SECTION FILE], [include TYPE SECTION FILE] or "
          "[import CONTEXT FILE]");
    }
    if (t.size() == 2) {
      append_to_list(top, t[0], t[1]);
      return &top.group(t[1], here());
    }
    warn("the group is named '" + inner + "', blanks included (as YARP names it)");
    return &top.group(inner, here());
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
