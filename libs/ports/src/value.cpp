#include "vtloc/ports/value.h"

#include "vtloc/ports/bottle.h"

namespace vtloc::ports {

std::int32_t encode_vocab32(std::string_view word) {
  std::uint32_t code = 0;
  for (std::size_t i = 0; i < word.size() && i < 4; ++i)
    code |= std::uint32_t(static_cast<unsigned char>(word[i])) << (8 * i);
  return static_cast<std::int32_t>(code);
}

std::int64_t encode_vocab64(std::string_view word) {
  std::uint64_t code = 0;
  for (std::size_t i = 0; i < word.size() && i < 8; ++i)
    code |= std::uint64_t(static_cast<unsigned char>(word[i])) << (8 * i);
  return static_cast<std::int64_t>(code);
}

std::string decode_vocab(std::int64_t code) {
  std::string s;
  auto u = static_cast<std::uint64_t>(code);
  for (int i = 0; i < 8; ++i) {
    char c = static_cast<char>((u >> (8 * i)) & 0xFF);
    if (c != 0) s.push_back(c);
  }
  return s;
}

Value::Value(const Bottle& list) : kind_(Kind::list), list_(std::make_unique<Bottle>(list)) {}

Value Value::makeInt8(std::int8_t v) {
  Value r;
  r.kind_ = Kind::int8;
  r.i_ = v;
  return r;
}
Value Value::makeInt16(std::int16_t v) {
  Value r;
  r.kind_ = Kind::int16;
  r.i_ = v;
  return r;
}
Value Value::makeInt64(std::int64_t v) {
  Value r;
  r.kind_ = Kind::int64;
  r.i_ = v;
  return r;
}
Value Value::makeFloat32(float v) {
  Value r;
  r.kind_ = Kind::float32;
  r.f_ = v;
  return r;
}
Value Value::makeBlob(std::string bytes) {
  Value r;
  r.kind_ = Kind::blob;
  r.s_ = std::move(bytes);
  return r;
}
Value Value::makeVocab32(std::string_view word) { return makeVocab32Code(encode_vocab32(word)); }
Value Value::makeVocab32Code(std::int32_t code) {
  Value r;
  r.kind_ = Kind::vocab32;
  r.i_ = static_cast<std::uint32_t>(code);  // zero-extended: 4 characters, not 8
  return r;
}
Value Value::makeVocab64(std::string_view word) { return makeVocab64Code(encode_vocab64(word)); }
Value Value::makeVocab64Code(std::int64_t code) {
  Value r;
  r.kind_ = Kind::vocab64;
  r.i_ = code;
  return r;
}
Value Value::makeList(Bottle list) {
  Value r;
  r.kind_ = Kind::list;
  r.list_ = std::make_unique<Bottle>(std::move(list));
  return r;
}
Value Value::makeDict(Bottle pairs) {
  Value r = makeList(std::move(pairs));
  r.kind_ = Kind::dict;
  return r;
}

Value::Value(const Value& o)
    : kind_(o.kind_),
      i_(o.i_),
      f_(o.f_),
      s_(o.s_),
      list_(o.list_ ? std::make_unique<Bottle>(*o.list_) : nullptr) {}
Value::Value(Value&& o) noexcept = default;
Value& Value::operator=(const Value& o) {
  if (this != &o) {
    Value copy(o);
    *this = std::move(copy);
  }
  return *this;
}
Value& Value::operator=(Value&& o) noexcept = default;
Value::~Value() = default;

bool Value::isInteger() const {
  return kind_ == Kind::int8 || kind_ == Kind::int16 || kind_ == Kind::int32 ||
         kind_ == Kind::int64;
}

bool Value::isBool() const { return kind_ == Kind::vocab32 && (i_ == 0 || i_ == '1'); }

std::int32_t Value::asInt32(std::int32_t fallback) const {
  if (isInteger() || isVocab()) return static_cast<std::int32_t>(i_);
  if (isFloat()) return static_cast<std::int32_t>(f_);
  return fallback;
}

std::int64_t Value::asInt64(std::int64_t fallback) const {
  if (isInteger() || isVocab()) return i_;
  if (isFloat()) return static_cast<std::int64_t>(f_);
  return fallback;
}

double Value::asFloat64(double fallback) const {
  if (isFloat()) return f_;
  if (isInteger()) return static_cast<double>(i_);
  return fallback;
}

bool Value::asBool(bool fallback) const {
  if (isBool()) return i_ != 0;
  if (isNumber()) return asFloat64() != 0.0;
  return fallback;
}

std::string Value::asString() const {
  if (isString()) return s_;
  if (isVocab()) return decode_vocab(i_);
  return {};
}

const std::string& Value::asBlob() const {
  static const std::string empty;
  return (isBlob() || isString()) ? s_ : empty;
}

std::int64_t Value::asVocabCode() const { return isVocab() ? i_ : 0; }

const Bottle* Value::asList() const { return (isList() || isDict()) ? list_.get() : nullptr; }
Bottle* Value::asList() { return (isList() || isDict()) ? list_.get() : nullptr; }

bool operator==(const Value& a, const Value& b) {
  if (a.kind_ != b.kind_ || a.i_ != b.i_ || a.s_ != b.s_) return false;
  if (a.isFloat() && !(a.f_ == b.f_ || (a.f_ != a.f_ && b.f_ != b.f_))) return false;
  if (a.list_ || b.list_) {
    if (!a.list_ || !b.list_) return false;
    return *a.list_ == *b.list_;
  }
  return true;
}

}  // namespace vtloc::ports
