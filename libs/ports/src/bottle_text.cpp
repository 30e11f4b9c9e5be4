// YARP text form of Bottles: parsing (BottleImpl::fromString/smartAdd) and printing.
#include <cerrno>
#include <cfloat>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/errors.h"

namespace vtloc::ports {
namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ','; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_hex(char c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

// ---- 4.x dialect: vtloc's strict parser (unchanged; the 3.x one below follows YARP 3.12.3).

// Integer syntax: [+-]digits or [+-]0x<1..8 hex digits>.
bool parse_integer(const std::string& t, std::int64_t& out) {
  std::size_t i = (t[0] == '+' || t[0] == '-') ? 1 : 0;
  if (i >= t.size()) return false;
  int base = 10;
  if (t.size() > i + 2 && t[i] == '0' && (t[i + 1] == 'x' || t[i + 1] == 'X')) {
    base = 16;
    if (t.size() - i - 2 > 8) return false;
    for (std::size_t k = i + 2; k < t.size(); ++k)
      if (!is_hex(t[k])) return false;
  } else {
    for (std::size_t k = i; k < t.size(); ++k)
      if (!is_digit(t[k])) return false;
  }
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(t.c_str(), &end, base);
  if (errno == ERANGE || *end != '\0') return false;
  out = v;
  return true;
}

bool parse_float(const std::string& t, double& out) {
  if (t == "inf" || t == "+inf" || t == "-inf" || t == "nan") {
    out = std::strtod(t.c_str(), nullptr);
    return true;
  }
  char c = t[0];
  if (!(is_digit(c) || c == '+' || c == '-' || c == '.')) return false;
  if (t.find_first_of(".eE") == std::string::npos) return false;
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (*end != '\0' || end == t.c_str()) return false;
  out = v;
  return true;
}

class TextParser {
 public:
  TextParser(std::string_view text, Dialect d, const BottleLimits& limits)
      : s_(text), dialect_(d), limits_(limits) {}

  Bottle parse() {
    Bottle b;
    parse_items(b, '\0', 0);
    return b;
  }

 private:
  [[noreturn]] void fail(const std::string& why, std::size_t at) const {
    throw ParseError("bottle text: " + why, at);
  }

  void count() {
    if (++items_ > limits_.max_items) fail("too many items", pos_);
  }

  void parse_items(Bottle& out, char close, std::size_t open_at) {
    for (;;) {
      while (pos_ < s_.size() && is_separator(s_[pos_])) ++pos_;
      if (pos_ >= s_.size()) {
        if (close != '\0')
          fail(std::string("unbalanced '") + (close == ')' ? '(' : '{') + "'", open_at);
        return;
      }
      char c = s_[pos_];
      if (c == close) {
        ++pos_;
        return;
      }
      if (c == ')' || c == '}' || c == ']') fail(std::string("unexpected '") + c + "'", pos_);
      count();
      if (c == '(') {
        if (depth_ + 1 > limits_.max_depth) fail("lists nested too deeply", pos_);
        std::size_t at = pos_++;
        ++depth_;
        Bottle sub;
        parse_items(sub, ')', at);
        --depth_;
        out.add(Value::makeList(std::move(sub)));
      } else if (c == '{') {
        out.add(parse_blob());
      } else if (c == '[') {
        out.add(parse_vocab());
      } else if (c == '"') {
        out.add(Value::makeString(parse_quoted()));
      } else {
        out.add(parse_bare());
      }
    }
  }

  Value parse_blob() {
    std::size_t at = pos_++;
    std::string bytes;
    for (;;) {
      while (pos_ < s_.size() && is_separator(s_[pos_])) ++pos_;
      if (pos_ >= s_.size()) fail("unbalanced '{'", at);
      if (s_[pos_] == '}') {
        ++pos_;
        return Value::makeBlob(std::move(bytes));
      }
      std::size_t start = pos_;
      while (pos_ < s_.size() && !is_separator(s_[pos_]) && s_[pos_] != '}') ++pos_;
      std::string tok(s_.substr(start, pos_ - start));
      std::int64_t v = 0;
      if (!parse_integer(tok, v) || v < -128 || v > 255)
        fail("blob byte '" + tok + "' is not 0..255", start);
      bytes.push_back(static_cast<char>(v & 0xFF));
    }
  }

  Value parse_vocab() {
    std::size_t at = pos_++;
    std::size_t end = s_.find(']', pos_);
    if (end == std::string_view::npos) fail("unbalanced '['", at);
    // NULs are dropped (they would vanish when printed) so that text round trips are exact.
    std::string word;
    for (char c : s_.substr(pos_, end - pos_))
      if (c != '\0') word.push_back(c);
    pos_ = end + 1;
    if (dialect_ == Dialect::yarp4 && word.size() > 4) return Value::makeVocab64(word);
    return Value::makeVocab32(word);
  }

  std::string parse_quoted() {
    std::size_t at = pos_++;
    std::string out;
    while (pos_ < s_.size()) {
      char c = s_[pos_++];
      if (c == '"') return out;
      if (c == '\\' && pos_ < s_.size()) {
        char e = s_[pos_++];
        switch (e) {
          case 'n':
            out.push_back('\n');
            break;
          case 'r':
            out.push_back('\r');
            break;
          case '0':
            out.push_back('\0');
            break;
          case 't':
            out.push_back('\t');
            break;
          default:
            out.push_back(e);
            break;  // \\ and \" and anything else: the character itself
        }
        continue;
      }
      out.push_back(c);
    }
    fail("unterminated string", at);
  }

  Value parse_bare() {
    std::string tok;
    bool escaped = false;
    while (pos_ < s_.size()) {
      char c = s_[pos_];
      if (c == '\\' && pos_ + 1 < s_.size()) {
        tok.push_back(s_[pos_ + 1]);
        pos_ += 2;
        escaped = true;
        continue;
      }
      if (is_separator(c) || c == '(' || c == ')' || c == '{' || c == '}' || c == '"') break;
      tok.push_back(c);
      ++pos_;
    }
    if (!escaped) {
      if (tok == "true") return Value::makeVocab32Code('1');
      if (tok == "false") return Value::makeVocab32Code(0);
      if (tok == "null") return Value::makeVocab32("null");
      std::int64_t i = 0;
      if (parse_integer(tok, i)) {
        if (i >= INT32_MIN && i <= INT32_MAX) return Value::makeInt32(static_cast<std::int32_t>(i));
        return Value::makeInt64(i);
      }
      double f = 0;
      if (parse_float(tok, f)) return Value::makeFloat64(f);
    }
    return Value::makeString(std::move(tok));
  }

  std::string_view s_;
  Dialect dialect_;
  const BottleLimits& limits_;
  std::size_t pos_ = 0;
  std::size_t depth_ = 0;
  std::size_t items_ = 0;
};

// ---- 3.x dialect: the token rules of YARP 3.12.3 (BottleImpl::fromString and smartAdd,
// Storable.cpp's Store*::fromString[Nested], numeric.h's from_string), quirks included: labs
// depend on them. The one deliberate difference: where YARP silently drops the rest of the text
// (an unterminated string, an unbalanced bracket, a trailing backslash) this throws ParseError.

// The C library reads and writes floats in the current locale; YARP swaps its decimal point
// for '.' both ways (numeric.h to_string/from_string), so does vtloc.
char locale_decimal_point() {
  const char* p = std::localeconv()->decimal_point;
  return (p != nullptr && p[0] != '\0') ? p[0] : '.';
}

enum class NumberKind : std::uint8_t { none, integer, floating };

// smartAdd's scan: which tokens are numbers, and of which kind.
NumberKind classify_number(const std::string& t) {
  bool number_like = true;
  bool leading = true;  // still in the run of 0, +, -, x at the start ("preamble")
  bool hex = false;
  std::size_t x_at = 0;
  int dots = 0;
  int signs = 0;
  bool floating = false;  // a '.', an 'e'/'E' outside hex, or inf/-inf/nan
  if (t == "inf" || t == "-inf" || t == "nan") {
    floating = true;  // note: "+inf" and "-nan" are not in the list, so they are strings
  } else {
    for (std::size_t i = 0; i < t.size(); ++i) {
      const char c = t[i];
      if (c == '.') {
        floating = true;
        if (++dots > 1) number_like = false;  // "1.2.3" is a string
      }
      if (!hex && (c == 'e' || c == 'E')) floating = true;
      if (leading && (c == 'x' || c == 'X')) {
        hex = true;
        x_at = i;
        continue;
      }
      if (leading && (c == '0' || c == '+' || c == '-')) {
        if (c != '0' && ++signs > 1) number_like = false;  // "+-5" is a string
        continue;
      }
      leading = false;
      // Signs and exponents may appear anywhere: "1-2" and "1e" pass this test.
      const bool allowed = is_digit(c) || c == '.' || c == 'e' || c == 'E' || c == '+' ||
                           c == '-' || (hex && is_hex(c));
      if (!allowed) {
        number_like = false;
        break;
      }
    }
  }
  if (hex && t.size() - (x_at + 1) > 8) number_like = false;  // only 32-bit hex: 9 digits = string
  const char c0 = t[0];
  const bool starts_number =
      is_digit(c0) || c0 == '+' || c0 == '-' || c0 == '.' || c0 == 'i' || c0 == 'n';
  if (!number_like || !starts_number || (c0 == '.' && t.size() == 1)) return NumberKind::none;
  return floating ? NumberKind::floating : NumberKind::integer;
}

// StoreInt64::fromString: strtoll with base 0 and no error check. So "010" is octal 8, "08" and
// "1-2" stop at the first bad character (0 and 1), "+" and "-" are 0, and values beyond int64
// saturate to INT64_MAX / INT64_MIN.
std::int64_t yarp3_integer(const std::string& t) {
  return static_cast<std::int64_t>(std::strtoll(t.c_str(), nullptr, 0));
}

// numeric.h from_string<float64_t>: inf, -inf and nan by name; otherwise strtod, and 0.0 unless it
// consumes the whole token. So "1e", "-e5" and "-." are 0.0, and "1e999" is inf.
double yarp3_float(const std::string& t) {
  if (t == "inf") return std::numeric_limits<double>::infinity();
  if (t == "-inf") return -std::numeric_limits<double>::infinity();
  if (t == "nan") return std::numeric_limits<double>::quiet_NaN();
  std::string local = t;
  const std::size_t dot = local.find('.');
  if (dot != std::string::npos) local[dot] = locale_decimal_point();
  char* end = nullptr;
  const double v = std::strtod(local.c_str(), &end);
  if (end == local.c_str() || end != local.c_str() + local.size()) return 0.0;
  return v;
}

// StoreString::fromStringNested: a token that starts with '"' loses its first and last
// characters, whatever they are; a backslash keeps the next character, except that \n, \r and \0
// become LF, CR and NUL. There is no \t: "\t" is the letter t.
std::string yarp3_unescape(const std::string& t) {
  std::string out;
  const bool quoted = !t.empty() && t[0] == '"';
  bool escaped = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (quoted && (i == 0 || i + 1 == t.size())) continue;
    const char c = t[i];
    if (escaped) {
      escaped = false;
      out.push_back(c == 'n' ? '\n' : c == 'r' ? '\r' : c == '0' ? '\0' : c);
    } else if (c == '\\') {
      escaped = true;
    } else {
      out.push_back(c);
    }
  }
  return out;
}

// A blob byte is Value::asInt32() of the item, cut to 8 bits (StoreBlob::fromString): strings,
// lists and blobs give 0, floats are truncated. YARP's float-to-int cast is undefined out of
// range; on x86-64 it gives INT32_MIN, whose low byte (0) is used here.
std::uint8_t yarp3_blob_byte(const Value& v) {
  std::int64_t i = 0;
  if (v.isInteger() || v.isVocab32()) {
    i = v.asInt64();
  } else if (v.isFloat()) {
    const double f = v.asFloat64();
    if (std::isfinite(f) && f > -2147483649.0 && f < 2147483648.0) i = static_cast<std::int64_t>(f);
  }
  return static_cast<std::uint8_t>(static_cast<std::uint64_t>(i) & 0xFF);
}

class Yarp3TextParser {
 public:
  Yarp3TextParser(const BottleLimits& limits, bool keep_drops)
      : limits_(limits), keep_drops_(keep_drops) {}

  // BottleImpl::fromString: splits `line` (which starts at byte `base` of the whole text) into
  // tokens and adds each. A separator (space, tab, CR, LF, comma) ends a token only outside
  // quotes and outside (), {}; brackets [] do not nest, so "[a b]" is the two tokens "[a" and
  // "b]". Brackets glue words: "a(b)" and "(a)(b)" are single tokens.
  void parse_line(std::string_view line, std::size_t base, Bottle& out, std::size_t depth) {
    bool quoted = false;
    bool escaped = false;
    bool trailing_backslash = false;
    int parens = 0;
    int braces = 0;
    std::size_t start = std::string_view::npos;        // where the current token began
    std::size_t first_close = std::string_view::npos;  // a ')' or '}' that went below zero
    // YARP appends a space to the text, which ends the last token.
    for (std::size_t k = 0; k <= line.size(); ++k) {
      const char c = k < line.size() ? line[k] : ' ';
      if (escaped) {
        escaped = false;
        trailing_backslash = k == line.size();  // it swallowed the final space
        continue;  // the character stays in the token (the backslash too)
      }
      if (c == '"') quoted = !quoted;
      if (!quoted) {
        if (c == '(') ++parens;
        if (c == ')') --parens;
        if (c == '{') ++braces;
        if (c == '}') --braces;
        if ((parens < 0 || braces < 0) && first_close == std::string_view::npos) first_close = k;
      }
      if (c == '\\') {
        escaped = true;
      } else if (!quoted && is_separator(c) && parens == 0 && braces == 0) {
        if (start != std::string_view::npos)
          add_token(std::string(line.substr(start, k - start)), base + start, out, depth);
        start = std::string_view::npos;
        first_close = std::string_view::npos;
        continue;
      }
      if (start == std::string_view::npos) start = k;
    }
    if (start == std::string_view::npos) return;
    // YARP drops this last token (and everything after a stray ')' or '}') without a word.
    if (trailing_backslash) drop("trailing '\\'", base + line.size() - 1, line.substr(start));
    if (quoted) drop("unterminated string", base + start, line.substr(start));
    if (first_close != std::string_view::npos) {
      drop(std::string("unexpected '") + line[first_close] + "'", base + first_close,
           line.substr(start));
    }
    drop(parens > 0 ? "unbalanced '('" : "unbalanced '{'", base + start, line.substr(start));
  }

  // The first text YARP dropped ("" when none); only when keeping YARP's drops.
  const std::string& dropped() const { return dropped_; }

 private:
  [[noreturn]] static void fail(const std::string& why, std::size_t at) {
    throw ParseError("bottle text: " + why, at);
  }

  // Text YARP drops: an error, or (keep_drops_) remembered and skipped as YARP does.
  void drop(const std::string& why, std::size_t at, std::string_view text) {
    if (!keep_drops_) fail(why, at);
    if (!dropped_.empty()) return;
    dropped_.append("'").append(text).append("' (").append(why).append(")");
  }

  // BottleImpl::smartAdd (and fromString's "null" check) for one token.
  void add_token(const std::string& t, std::size_t at, Bottle& out, std::size_t depth) {
    if (++items_ > limits_.max_items) fail("too many items", at);
    if (t == "null") {
      out.add(Value::makeVocab32("null"));
      return;
    }
    switch (classify_number(t)) {
      case NumberKind::integer: {
        // Read as int64, kept as int32 when it fits.
        const std::int64_t v = yarp3_integer(t);
        if (v >= INT32_MIN && v <= INT32_MAX)
          out.add(Value::makeInt32(static_cast<std::int32_t>(v)));
        else
          out.add(Value::makeInt64(v));
        return;
      }
      case NumberKind::floating:
        out.add(Value::makeFloat64(yarp3_float(t)));
        return;
      case NumberKind::none:
        break;
    }
    // The inner text of "(...)", "[...]" and "{...}" drops the first and the last character,
    // whatever the last one is ("(a)b" is the list of "a)" which is dropped: see parse_line).
    const auto inner = [&t] { return t.size() >= 2 ? t.substr(1, t.size() - 2) : std::string(); };
    if (t[0] == '(') {
      if (depth + 1 > limits_.max_depth) fail("lists nested too deeply", at);
      Bottle sub;
      parse_line(inner(), at + 1, sub, depth + 1);
      out.add(Value::makeList(std::move(sub)));
    } else if (t[0] == '[') {
      // StoreVocab32: the first 4 characters, NULs included; "[go" is [g], "[" is 0 (false).
      out.add(Value::makeVocab32(inner()));
    } else if (t[0] == '{') {
      if (depth + 1 > limits_.max_depth) fail("lists nested too deeply", at);
      Bottle items;
      parse_line(inner(), at + 1, items, depth + 1);
      std::string bytes;
      bytes.reserve(items.size());
      for (std::size_t k = 0; k < items.size(); ++k)
        bytes.push_back(static_cast<char>(yarp3_blob_byte(items.get(k))));
      out.add(Value::makeBlob(std::move(bytes)));
    } else {
      std::string s = yarp3_unescape(t);
      // Unquoted true/false are vocabs, also when spelt with escapes (tru\e).
      if (t[0] != '"' && s == "true")
        out.add(Value::makeVocab32Code('1'));
      else if (t[0] != '"' && s == "false")
        out.add(Value::makeVocab32Code(0));
      else
        out.add(Value::makeString(std::move(s)));
    }
  }

  const BottleLimits& limits_;
  bool keep_drops_;
  std::string dropped_;
  std::size_t items_ = 0;
};

// numeric.h to_string, used by StoreFloat32::toString and StoreFloat64::toString alike: "%.*g"
// with DECIMAL_DIG (21 on x86-64) significant digits also for float32, which is widened to double
// (0.1f prints as 0.100000001490116119385). The locale's decimal point becomes '.'. ".0" is
// appended when there is neither a point nor an 'e', except to exactly inf, -inf and nan, so a
// negative NaN prints as "-nan.0" (it reads back as a string).
std::string format_float(double v) {
  char buf[64 + DECIMAL_DIG];
  std::snprintf(buf, sizeof buf, "%.*g", DECIMAL_DIG, v);
  std::string s(buf);
  const char* point = std::localeconv()->decimal_point;
  const std::size_t at = (point != nullptr && point[0] != '\0') ? s.find(point) : std::string::npos;
  if (at != std::string::npos) {
    s[at] = '.';
    const std::size_t len = std::char_traits<char>::length(point);
    if (len > 1) s.erase(at + 1, len - 1);
  } else if (s.find('e') == std::string::npos && s != "inf" && s != "-inf" && s != "nan") {
    s += ".0";
  }
  return s;
}

bool plain_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || is_digit(c) || c == '_' || c == '.' ||
         c == '-';
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on "x" + std::string + "y" at -O3.
std::string bracket(char open, const std::string& inner, char close) {
  std::string out;
  out.reserve(inner.size() + 2);
  out.push_back(open);
  out += inner;
  out.push_back(close);
  return out;
}

}  // namespace

Bottle Bottle::fromString(std::string_view text, Dialect d, const BottleLimits& limits) {
  if (d == Dialect::yarp4) return TextParser(text, d, limits).parse();
  Bottle b;
  Yarp3TextParser(limits, false).parse_line(text, 0, b, 0);
  return b;
}

Bottle Bottle::fromStringAsYarp(std::string_view text, std::string& dropped,
                                const BottleLimits& limits) {
  Bottle b;
  Yarp3TextParser parser(limits, true);
  parser.parse_line(text, 0, b, 0);
  dropped = parser.dropped();
  return b;
}

std::string quote_if_needed(std::string_view s) {
  bool quote = s.empty() || s == "true" || s == "false" || s == "null" || s == "inf" ||
               s == "nan" || is_digit(s[0]) || s[0] == '.' || s[0] == '-';
  for (char c : s) quote = quote || !plain_char(c);
  if (!quote) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '\\':
        out += "\\\\";
        break;
      case '"':
        out += "\\\"";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\0':
        out += "\\0";
        break;
      default:
        out.push_back(c);
    }
  }
  out.push_back('"');
  return out;
}

std::string Value::toString() const {
  switch (kind_) {
    case Kind::null:
      return {};
    case Kind::int8:
    case Kind::int16:
    case Kind::int32:
    case Kind::int64:
      return std::to_string(i_);
    case Kind::float32:
    case Kind::float64:
      return format_float(f_);
    case Kind::vocab32:
      if (i_ == '1') return "true";
      if (i_ == 0) return "false";
      return bracket('[', decode_vocab(i_), ']');
    case Kind::vocab64:
      return bracket('[', decode_vocab(i_), ']');
    case Kind::string:
      return quote_if_needed(s_);
    case Kind::blob: {
      std::string out = "{";
      for (std::size_t k = 0; k < s_.size(); ++k) {
        if (k) out.push_back(' ');
        out += std::to_string(static_cast<unsigned char>(s_[k]));
      }
      out.push_back('}');
      return out;
    }
    case Kind::list:
    case Kind::dict:
      return bracket('(', list_->toString(), ')');
  }
  return {};
}

std::string Bottle::toString() const {
  std::string out;
  for (std::size_t k = 0; k < items_.size(); ++k) {
    if (k) out.push_back(' ');
    out += items_[k].toString();
  }
  return out;
}

void BottleTextScanner::feed(std::string_view more) {
  for (char c : more) {
    if (escaped_) {  // the escaped character (a newline after a trailing '\' continues)
      escaped_ = false;
      continue;
    }
    if (c == '\\') {
      escaped_ = true;
    } else if (quoted_) {
      quoted_ = c != '"';
    } else if (c == '"') {
      quoted_ = true;
    } else if (c == '(' || c == '{') {
      ++depth_;
    } else if ((c == ')' || c == '}') && depth_ > 0) {
      --depth_;
    }
  }
}

bool bottle_text_needs_more(std::string_view text) {
  BottleTextScanner s;
  s.feed(text);
  return s.needs_more();
}

}  // namespace vtloc::ports
