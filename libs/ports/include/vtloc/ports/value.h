#pragma once
// One item of a Bottle: a number, string, blob, vocab, nested list or dict (YARP's Value).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace vtloc::ports {

class Bottle;

// Vocabs are short words packed into an integer, first character in the lowest byte.
std::int32_t encode_vocab32(std::string_view word);  // first 4 characters
std::int64_t encode_vocab64(std::string_view word);  // first 8 characters
std::string decode_vocab(std::int64_t code);         // zero bytes are skipped

class Value {
 public:
  enum class Kind : std::uint8_t {
    null,
    int8,
    int16,
    int32,
    int64,
    float32,
    float64,
    vocab32,
    vocab64,
    string,
    blob,
    list,
    dict,  // a list of (key value) pairs, tagged LIST|DICT on the wire
  };

  Value() = default;  // null (also what lookups return when nothing is found)
  Value(std::int32_t v) : kind_(Kind::int32), i_(v) {}             // NOLINT: implicit like YARP
  Value(double v) : kind_(Kind::float64), f_(v) {}                 // NOLINT
  Value(std::string s) : kind_(Kind::string), s_(std::move(s)) {}  // NOLINT
  Value(const char* s) : Value(std::string(s)) {}                  // NOLINT
  explicit Value(const Bottle& list);

  static Value makeInt8(std::int8_t v);
  static Value makeInt16(std::int16_t v);
  static Value makeInt32(std::int32_t v) { return Value(v); }
  static Value makeInt64(std::int64_t v);
  static Value makeFloat32(float v);
  static Value makeFloat64(double v) { return Value(v); }
  static Value makeString(std::string s) { return Value(std::move(s)); }
  static Value makeBlob(std::string bytes);
  static Value makeVocab32(std::string_view word);
  static Value makeVocab32Code(std::int32_t code);
  static Value makeVocab64(std::string_view word);
  static Value makeVocab64Code(std::int64_t code);
  static Value makeList(Bottle list);
  static Value makeDict(Bottle pairs);  // each item should be a (key value) list

  Value(const Value& o);
  Value(Value&& o) noexcept;
  Value& operator=(const Value& o);
  Value& operator=(Value&& o) noexcept;
  ~Value();

  Kind kind() const { return kind_; }
  bool isNull() const { return kind_ == Kind::null; }
  bool isInt8() const { return kind_ == Kind::int8; }
  bool isInt16() const { return kind_ == Kind::int16; }
  bool isInt32() const { return kind_ == Kind::int32; }
  bool isInt64() const { return kind_ == Kind::int64; }
  bool isFloat32() const { return kind_ == Kind::float32; }
  bool isFloat64() const { return kind_ == Kind::float64; }
  bool isVocab32() const { return kind_ == Kind::vocab32; }
  bool isVocab64() const { return kind_ == Kind::vocab64; }
  bool isVocab() const { return isVocab32() || isVocab64(); }
  bool isString() const { return kind_ == Kind::string; }
  bool isBlob() const { return kind_ == Kind::blob; }
  bool isList() const { return kind_ == Kind::list; }
  bool isDict() const { return kind_ == Kind::dict; }
  bool isInteger() const;  // int8/16/32/64
  bool isFloat() const { return isFloat32() || isFloat64(); }
  bool isNumber() const { return isInteger() || isFloat(); }
  // Unquoted true/false parse as vocab32 '1' / 0 (YARP has no bool type).
  bool isBool() const;

  // Conversions as in YARP: numbers convert among themselves, anything else gives `fallback`.
  std::int32_t asInt32(std::int32_t fallback = 0) const;
  std::int64_t asInt64(std::int64_t fallback = 0) const;
  double asFloat64(double fallback = 0.0) const;
  bool asBool(bool fallback = false) const;  // vocab true/false, or a non-zero number
  // The string of a string; the word of a vocab; "" otherwise (use toString() for text form).
  std::string asString() const;
  const std::string& asBlob() const;  // the bytes of a blob or string; "" otherwise
  std::int64_t asVocabCode() const;   // the code of a vocab; 0 otherwise
  const Bottle* asList() const;       // the items of a list or dict; nullptr otherwise
  Bottle* asList();

  // YARP text form of this one item (strings quoted when needed, lists in parentheses).
  std::string toString() const;

  friend bool operator==(const Value& a, const Value& b);

 private:
  Kind kind_ = Kind::null;
  std::int64_t i_ = 0;  // integers and vocab codes
  double f_ = 0.0;      // floats
  std::string s_;       // string and blob bytes
  std::unique_ptr<Bottle> list_;
};

}  // namespace vtloc::ports
