// YARP text form of Bottles: parsing (BottleImpl::fromString/smartAdd) and printing.
#include <cerrno>
#include <cfloat>
#include <cstdio>
#include <cstdlib>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/errors.h"

namespace vtloc::ports {
namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ','; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_hex(char c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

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

std::string format_float(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  std::string s(buf);
  // YARP appends ".0" to integral values so that they read back as floats.
  if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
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
  return TextParser(text, d, limits).parse();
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
      return format_float(f_, FLT_DECIMAL_DIG);
    case Kind::float64:
      return format_float(f_, DECIMAL_DIG);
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
