// Binary ("synch") form of Bottles in YARP 3.x and 4.x dialects (BottleImpl::synch / read).
#include <algorithm>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/byte_order.h"
#include "vtloc/ports/byte_source.h"
#include "vtloc/ports/errors.h"

namespace vtloc::ports {
namespace {

std::int32_t specialization(const Bottle& b, Dialect d);

std::int32_t wire_tag(const Value& v, Dialect d) {
  switch (v.kind()) {
    case Value::Kind::int8:
      return tag::int8;
    case Value::Kind::int16:
      return tag::int16;
    case Value::Kind::int32:
      return tag::int32;
    case Value::Kind::int64:
      return tag::int64;
    case Value::Kind::float32:
      return tag::float32(d);
    case Value::Kind::float64:
      return tag::float64(d);
    case Value::Kind::vocab32:
      return tag::vocab32;
    // 3.x has no vocab64: it is cut to its first 4 characters, as 3.x itself does.
    case Value::Kind::vocab64:
      return d == Dialect::yarp4 ? tag::vocab64 : tag::vocab32;
    case Value::Kind::string:
      return tag::string;
    case Value::Kind::blob:
      return tag::blob;
    case Value::Kind::list:
      return tag::list | specialization(*v.asList(), d);
    case Value::Kind::dict:
      return tag::list | tag::dict;
    case Value::Kind::null:
      break;
  }
  throw std::invalid_argument("binary bottle: a null Value cannot be serialized");
}

// All items share one non-list tag: that tag, and the items are written without tags.
std::int32_t specialization(const Bottle& b, Dialect d) {
  if (b.empty()) return 0;
  std::int32_t t = wire_tag(b.get(0), d);
  if (t & tag::list) return 0;
  for (const Value& v : b.items())
    if (wire_tag(v, d) != t) return 0;
  return t;
}

void write_body(const Bottle& b, std::int32_t spec, std::string& out, Dialect d);

void write_raw(const Value& v, std::string& out, Dialect d) {
  switch (v.kind()) {
    case Value::Kind::int8:
      put_le(out, static_cast<std::int8_t>(v.asInt64()));
      break;
    case Value::Kind::int16:
      put_le(out, static_cast<std::int16_t>(v.asInt64()));
      break;
    case Value::Kind::int32:
      put_le(out, static_cast<std::int32_t>(v.asInt64()));
      break;
    case Value::Kind::int64:
      put_le(out, v.asInt64());
      break;
    case Value::Kind::float32:
      put_le(out, static_cast<float>(v.asFloat64()));
      break;
    case Value::Kind::float64:
      put_le(out, v.asFloat64());
      break;
    case Value::Kind::vocab32:
      put_le(out, static_cast<std::int32_t>(v.asVocabCode()));
      break;
    case Value::Kind::vocab64:
      if (d == Dialect::yarp4) {
        put_le(out, v.asVocabCode());
      } else {
        put_le(out, static_cast<std::int32_t>(v.asVocabCode() & 0xFFFFFFFF));
      }
      break;
    case Value::Kind::string:
    case Value::Kind::blob:
      put_i32(out, static_cast<std::int32_t>(v.asBlob().size()));
      out += v.asBlob();
      break;
    case Value::Kind::list: {
      const Bottle& sub = *v.asList();
      write_body(sub, specialization(sub, d), out, d);
      break;
    }
    case Value::Kind::dict:
      v.asList()->appendBinary(out, d);
      break;
    case Value::Kind::null:
      break;
  }
}

void write_body(const Bottle& b, std::int32_t spec, std::string& out, Dialect d) {
  put_i32(out, static_cast<std::int32_t>(b.size()));
  for (const Value& v : b.items()) {
    if (spec == 0) put_i32(out, wire_tag(v, d));
    write_raw(v, out, d);
  }
}

std::size_t raw_min_size(std::int32_t t) {
  switch (t) {
    case tag::int8:
      return 1;
    case tag::int16:
      return 2;
    default:
      return 4;
  }
}

class Decoder {
 public:
  Decoder(ByteSource& src, Dialect d, const BottleLimits& limits)
      : src_(src), dialect_(d), limits_(limits), start_(src.position()) {}

  Bottle read_top(std::size_t depth) {
    std::size_t at = src_.position();
    std::int32_t t = i32();
    if ((t & ~0xFF) != tag::list) fail("top-level tag " + std::to_string(t) + " is not a list", at);
    Bottle b;
    read_body(b, t & 0xFF, depth);
    return b;
  }

 private:
  [[noreturn]] void fail(const std::string& why, std::size_t at) const {
    throw ParseError("binary bottle: " + why, at);
  }

  const char* take(std::size_t n) {
    if (src_.position() - start_ + n > limits_.max_bytes)
      fail("larger than the limit of " + std::to_string(limits_.max_bytes) + " bytes",
           src_.position());
    return src_.take(n);
  }
  std::int32_t i32() { return get_i32(take(4)); }

  void check_sub(std::int32_t sub, std::size_t at) {
    switch (sub) {
      case 0:
      case tag::int8:
      case tag::int16:
      case tag::int32:
      case tag::int64:
      case tag::vocab32:
      case tag::vocab64:
      case tag::string:
      case tag::blob:
      case tag::float32_v3:
      case tag::float64_v4:
      case tag::float64_v3:
        return;
      default:
        fail("unknown list specialization " + std::to_string(sub), at);
    }
  }

  void read_body(Bottle& b, std::int32_t sub, std::size_t depth) {
    if (depth > limits_.max_depth) fail("lists nested too deeply", src_.position());
    check_sub(sub, src_.position());
    std::size_t at = src_.position();
    std::int32_t n = i32();
    if (n < 0) fail("negative item count " + std::to_string(n), at);
    std::size_t count = static_cast<std::size_t>(n);
    std::size_t min_each = sub ? raw_min_size(sub) : 4;
    if (count > src_.available() / min_each)
      fail("item count " + std::to_string(n) + " exceeds the input", at);
    items_ += count;
    if (items_ > limits_.max_items) fail("too many items", at);
    b.items().reserve(std::min<std::size_t>(count, 1u << 16));
    for (std::size_t k = 0; k < count; ++k) {
      std::size_t item_at = src_.position();
      std::int32_t t = sub ? sub : i32();
      b.add(read_item(t, depth, item_at));
    }
  }

  std::string read_bytes() {
    std::size_t at = src_.position();
    std::int32_t len = i32();
    if (len < 0) fail("negative length " + std::to_string(len), at);
    if (static_cast<std::size_t>(len) > src_.available())
      fail("length " + std::to_string(len) + " exceeds the input", at);
    const char* p = take(static_cast<std::size_t>(len));
    return std::string(p, static_cast<std::size_t>(len));
  }

  Value read_item(std::int32_t t, std::size_t depth, std::size_t at) {
    switch (t) {
      case tag::int8:
        return Value::makeInt8(get_le<std::int8_t>(take(1)));
      case tag::int16:
        return Value::makeInt16(get_le<std::int16_t>(take(2)));
      case tag::int32:
        return Value::makeInt32(i32());
      case tag::int64:
        return Value::makeInt64(get_le<std::int64_t>(take(8)));
      case tag::vocab32:
        return Value::makeVocab32Code(i32());
      case tag::vocab64:
        return Value::makeVocab64Code(get_le<std::int64_t>(take(8)));
      case tag::float32_v3:
        return Value::makeFloat32(get_le<float>(take(4)));
      case tag::float64_v4:
        return Value::makeFloat64(get_le<double>(take(8)));
      case 10:  // the one ambiguous tag: float64 in 3.x, float32 in 4.x
        if (dialect_ == Dialect::yarp3) return Value::makeFloat64(get_le<double>(take(8)));
        return Value::makeFloat32(get_le<float>(take(4)));
      // Strings keep every byte, a trailing NUL too (as 3.12 and 4.0 do), so that round trips
      // are exact; writers before 2015 that appended a NUL show it as a last character.
      case tag::string:
        return Value::makeString(read_bytes());
      case tag::blob:
        return Value::makeBlob(read_bytes());
      default:
        break;
    }
    if (t == (tag::list | tag::dict)) {
      if (depth + 1 > limits_.max_depth) fail("lists nested too deeply", at);
      return Value::makeDict(read_top(depth + 1));
    }
    if ((t & ~0xFF) == tag::list) {
      Bottle sub;
      read_body(sub, t & 0xFF, depth + 1);
      return Value::makeList(std::move(sub));
    }
    fail("unrecognized object code " + std::to_string(t), at);
  }

  ByteSource& src_;
  Dialect dialect_;
  const BottleLimits& limits_;
  std::size_t start_;
  std::size_t items_ = 0;
};

}  // namespace

void Bottle::appendBinary(std::string& out, Dialect d) const {
  std::int32_t spec = specialization(*this, d);
  put_i32(out, tag::list | spec);
  write_body(*this, spec, out, d);
}

std::string Bottle::toBinary(Dialect d) const {
  std::string out;
  appendBinary(out, d);
  return out;
}

Bottle read_binary_bottle(ByteSource& src, Dialect d, const BottleLimits& limits) {
  return Decoder(src, d, limits).read_top(0);
}

Bottle Bottle::fromBinary(std::string_view bytes, Dialect d, const BottleLimits& limits,
                          std::size_t* consumed) {
  MemorySource src(bytes);
  Bottle b = read_binary_bottle(src, d, limits);
  if (consumed != nullptr) {
    *consumed = src.position();
  } else if (src.position() != bytes.size()) {
    throw ParseError(
        "binary bottle: " + std::to_string(bytes.size() - src.position()) + " trailing bytes",
        src.position());
  }
  return b;
}

}  // namespace vtloc::ports
