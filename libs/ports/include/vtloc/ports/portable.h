#pragma once
// What a port can carry: a type T with wire functions found by argument-dependent lookup,
//   void write_wire(const T&, std::string& out, Dialect);
//   void read_wire(T&, std::string_view bytes, Dialect, const BottleLimits&);  // throws ParseError
// Bottle, Vector, Matrix, Stamp, PointCloudXYZ, Image and ImageOf<P> (image.h) provide them.

#include <string>
#include <string_view>

#include "vtloc/ports/bottle.h"

namespace vtloc::ports {

inline void write_wire(const Bottle& b, std::string& out, Dialect d) { b.appendBinary(out, d); }
inline void read_wire(Bottle& b, std::string_view bytes, Dialect d, const BottleLimits& limits) {
  b = Bottle::fromBinary(bytes, d, limits);
}

template <typename T>
concept Portable = requires(const T& c, T& m, std::string& out, std::string_view in, Dialect d,
                            const BottleLimits& l) {
  write_wire(c, out, d);
  read_wire(m, in, d, l);
};

}  // namespace vtloc::ports
