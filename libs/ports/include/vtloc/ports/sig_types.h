#pragma once
// YARP's standard signal types as they travel on the wire (yarp::sig::Vector, Matrix,
// yarp::os::Stamp): each is a specialised Bottle, so stock `yarp read` prints them.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/ports/bottle.h"

namespace vtloc::ports {

// yarp::sig::Vector: int32 LIST|FLOAT64, int32 n, n raw doubles.
struct Vector {
  std::vector<double> values;
  friend bool operator==(const Vector&, const Vector&) = default;
};
void write_wire(const Vector& v, std::string& out, Dialect d);
inline bool empty_on_wire(const Vector& v) { return v.values.empty(); }  // see portable.h
// Also accepts any Bottle of numbers (e.g. typed on a text connection).
void read_wire(Vector& v, std::string_view bytes, Dialect d, const BottleLimits& limits);

// yarp::sig::Matrix, row-major: (int32 rows) (int32 cols) (LIST|FLOAT64 data).
struct Matrix {
  std::int32_t rows = 0;
  std::int32_t cols = 0;
  std::vector<double> values;  // rows*cols, row-major
  double& operator()(int r, int c) { return values[static_cast<std::size_t>(r * cols + c)]; }
  double operator()(int r, int c) const { return values[static_cast<std::size_t>(r * cols + c)]; }
  friend bool operator==(const Matrix&, const Matrix&) = default;
};
void write_wire(const Matrix& m, std::string& out, Dialect d);
inline bool empty_on_wire(const Matrix& m) { return m.values.empty(); }
void read_wire(Matrix& m, std::string_view bytes, Dialect d, const BottleLimits& limits);

// yarp::os::Stamp: a sequence number and a time in seconds. Travels as envelope text
// "seq time" (%d %.15g) or as the Bottle (int32 seq) (float64 time).
struct Stamp {
  std::int32_t seq = 0;
  double time = 0.0;
  std::string toText() const;
  static Stamp fromText(std::string_view text);  // throws ParseError
  friend bool operator==(const Stamp&, const Stamp&) = default;
};
void write_wire(const Stamp& s, std::string& out, Dialect d);
void read_wire(Stamp& s, std::string_view bytes, Dialect d, const BottleLimits& limits);

}  // namespace vtloc::ports
