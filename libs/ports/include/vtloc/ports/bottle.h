#pragma once
// Bottle: YARP's list of Values, with its text form (what `yarp read` prints) and its binary
// wire form in either dialect. Malformed input throws ParseError naming the byte offset.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/ports/dialect.h"
#include "vtloc/ports/value.h"

namespace vtloc::ports {

// Hard limits that protect decoders from hostile input.
struct BottleLimits {
  std::size_t max_depth = 64;          // nesting of lists
  std::size_t max_items = 16u << 20;   // items in total
  std::size_t max_bytes = 256u << 20;  // bytes of binary input a decoder may consume
};

class Bottle {
 public:
  Bottle() = default;
  // Parses YARP text form (throws ParseError) with the rules of the default dialect.
  explicit Bottle(std::string_view text);
  Bottle(std::initializer_list<Value> items) : items_(items) {}

  // ---- building
  void add(Value v) { items_.push_back(std::move(v)); }
  void addInt8(std::int8_t v) { add(Value::makeInt8(v)); }
  void addInt16(std::int16_t v) { add(Value::makeInt16(v)); }
  void addInt32(std::int32_t v) { add(Value::makeInt32(v)); }
  void addInt64(std::int64_t v) { add(Value::makeInt64(v)); }
  void addFloat32(float v) { add(Value::makeFloat32(v)); }
  void addFloat64(double v) { add(Value::makeFloat64(v)); }
  void addString(std::string s) { add(Value::makeString(std::move(s))); }
  void addVocab32(std::string_view word) { add(Value::makeVocab32(word)); }
  void addVocab64(std::string_view word) { add(Value::makeVocab64(word)); }
  void addBlob(std::string bytes) { add(Value::makeBlob(std::move(bytes))); }
  // Appends an empty nested list and returns it (valid until the next add to this Bottle).
  Bottle& addList();
  void append(const Bottle& other);  // appends other's items
  void clear() { items_.clear(); }

  // ---- reading
  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  // The i-th item, or a null Value when out of range (as YARP's get()).
  const Value& get(std::size_t i) const;
  Value& operator[](std::size_t i) { return items_.at(i); }
  const std::vector<Value>& items() const { return items_; }
  std::vector<Value>& items() { return items_; }
  Bottle tail() const;  // all but the first item

  // Key lookup as in YARP: in a Bottle `k1 v1 (k2 v2 ...)`, find("k1") is v1 (the item after a
  // matching string/vocab item) and find("k2") is v2 (the second item of a sub-list headed
  // by k2). Null when not found.
  const Value& find(std::string_view key) const;
  // The whole sub-list headed by `key` (including the key), or an empty Bottle.
  Bottle findGroup(std::string_view key) const;
  bool check(std::string_view key) const { return !find(key).isNull() || hasGroup(key); }

  // ---- text form
  std::string toString() const;
  // yarp3: YARP 3.12.3's token rules, quirks included ("010" is 8, "1e" is 0.0, "a(b)" one
  // string), except that text YARP would silently drop throws ParseError. yarp4: vtloc's strict
  // parser (decimal integers, malformed numbers stay strings, bad blobs and "[go" throw).
  static Bottle fromString(std::string_view text, Dialect d = default_dialect(),
                           const BottleLimits& limits = {});
  // The 3.x dialect exactly as YARP 3.12.3 reads it, its silent drops included: the text
  // fromString refuses (an unterminated string, an unbalanced bracket, a trailing backslash,
  // a stray ')') is skipped as YARP skips it, and `dropped` says what went ("" when nothing).
  static Bottle fromStringAsYarp(std::string_view text, std::string& dropped,
                                 const BottleLimits& limits = {});

  // ---- binary form (YARP "synch" form: int32 256+S, int32 count, items)
  std::string toBinary(Dialect d = default_dialect()) const;
  void appendBinary(std::string& out, Dialect d = default_dialect()) const;
  // Decodes exactly one Bottle from the start of `bytes`; `consumed` (if given) receives the
  // number of bytes used. Without `consumed`, trailing bytes are an error.
  static Bottle fromBinary(std::string_view bytes, Dialect d = default_dialect(),
                           const BottleLimits& limits = {}, std::size_t* consumed = nullptr);

  friend bool operator==(const Bottle& a, const Bottle& b) { return a.items_ == b.items_; }

 private:
  bool hasGroup(std::string_view key) const;
  std::vector<Value> items_;
};

// True while a text Bottle is incomplete: brackets or quotes unbalanced, or a trailing
// backslash (how YARP's text carriers decide to read another line).
bool bottle_text_needs_more(std::string_view text);

// The same decision made incrementally, piece by piece as lines are appended, so that reading
// a message of N continuation lines costs O(size) rather than O(N · size).
class BottleTextScanner {
 public:
  void feed(std::string_view more);
  bool needs_more() const { return escaped_ || quoted_ || depth_ > 0; }

 private:
  long depth_ = 0;
  bool quoted_ = false;
  bool escaped_ = false;  // the last character fed was an unescaped backslash
};

// Quotes a string as YARP prints it inside a Bottle (quoted only if needed).
std::string quote_if_needed(std::string_view s);

}  // namespace vtloc::ports

namespace vtloc::ports {
class ByteSource;
// Decodes one binary Bottle from a byte source (e.g. a socket) under the given limits.
Bottle read_binary_bottle(ByteSource& src, Dialect d = default_dialect(),
                          const BottleLimits& limits = {});
}  // namespace vtloc::ports
