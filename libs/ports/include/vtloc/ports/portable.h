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

// YARP's readers refuse some values that write fine (VectorBase::read fails on a zero length:
// an empty Vector, Matrix or PointCloud); a type says which with
//   bool empty_on_wire(const T&);
// and ports do not send those (a YARP BufferedPort reader would drop the message anyway).
template <typename T>
bool refused_by_yarp_readers(const T& v) {
  if constexpr (requires { empty_on_wire(v); })
    return empty_on_wire(v);
  else
    return false;
}

template <typename T>
concept Portable = requires(const T& c, T& m, std::string& out, std::string_view in, Dialect d,
                            const BottleLimits& l) {
  write_wire(c, out, d);
  read_wire(m, in, d, l);
};

}  // namespace vtloc::ports
