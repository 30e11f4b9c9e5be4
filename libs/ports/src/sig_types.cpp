#include "vtloc/ports/sig_types.h"

#include <cstdint>
#include <cstdio>

#include "vtloc/ports/byte_order.h"
#include "vtloc/ports/errors.h"

namespace vtloc::ports {
namespace {

void put_doubles(std::string& out, const std::vector<double>& v, Dialect d) {
  put_i32(out, tag::list | tag::float64(d));
  put_i32(out, static_cast<std::int32_t>(v.size()));
  for (double x : v) put_le(out, x);
}

std::vector<double> numbers_of(const Bottle& b, const char* what) {
  std::vector<double> v;
  v.reserve(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!b.get(i).isNumber())
      throw ParseError(std::string(what) + ": item " + std::to_string(i) + " is not a number", 0);
    v.push_back(b.get(i).asFloat64());
  }
  return v;
}

}  // namespace

void write_wire(const Vector& v, std::string& out, Dialect d) { put_doubles(out, v.values, d); }

void read_wire(Vector& v, std::string_view bytes, Dialect d, const BottleLimits& limits) {
  v.values = numbers_of(Bottle::fromBinary(bytes, d, limits), "vector");
}

void write_wire(const Matrix& m, std::string& out, Dialect d) {
  if (m.rows < 0 || m.cols < 0 || m.values.size() != static_cast<std::size_t>(m.rows) * m.cols)
    throw std::invalid_argument("matrix: values.size() != rows*cols");
  put_i32(out, tag::list);
  put_i32(out, 3);
  put_i32(out, tag::int32);
  put_i32(out, m.rows);
  put_i32(out, tag::int32);
  put_i32(out, m.cols);
  put_doubles(out, m.values, d);
}

void read_wire(Matrix& m, std::string_view bytes, Dialect d, const BottleLimits& limits) {
  Bottle b = Bottle::fromBinary(bytes, d, limits);
  if (b.size() != 3 || !b.get(0).isInteger() || !b.get(1).isInteger() || !b.get(2).isList())
    throw ParseError("matrix: expected (rows cols (data...))", 0);
  std::int64_t r = b.get(0).asInt64(), c = b.get(1).asInt64();
  std::vector<double> vals = numbers_of(*b.get(2).asList(), "matrix");
  if (r < 0 || c < 0 || r > INT32_MAX || c > INT32_MAX ||
      static_cast<std::uint64_t>(r) * static_cast<std::uint64_t>(c) != vals.size())
    throw ParseError("matrix: " + std::to_string(vals.size()) + " values for " + std::to_string(r) +
                         "x" + std::to_string(c),
                     0);
  m.rows = static_cast<std::int32_t>(r);
  m.cols = static_cast<std::int32_t>(c);
  m.values = std::move(vals);
}

std::string Stamp::toText() const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d %.15g", seq, time);
  return buf;
}

Stamp Stamp::fromText(std::string_view text) {
  Bottle b = Bottle::fromString(text);
  if (b.size() < 2 || !b.get(0).isInteger() || !b.get(1).isNumber())
    throw ParseError("stamp: expected \"seq time\", got \"" + std::string(text) + "\"", 0);
  return Stamp{b.get(0).asInt32(), b.get(1).asFloat64()};
}

void write_wire(const Stamp& s, std::string& out, Dialect d) {
  put_i32(out, tag::list);
  put_i32(out, 2);
  put_i32(out, tag::int32);
  put_i32(out, s.seq);
  put_i32(out, tag::float64(d));
  put_le(out, s.time);
}

void read_wire(Stamp& s, std::string_view bytes, Dialect d, const BottleLimits& limits) {
  Bottle b = Bottle::fromBinary(bytes, d, limits);
  if (b.size() != 2 || !b.get(0).isInteger() || !b.get(1).isNumber())
    throw ParseError("stamp: expected (seq time)", 0);
  s.seq = b.get(0).asInt32();
  s.time = b.get(1).asFloat64();
}

}  // namespace vtloc::ports
