// Fuzzes the Bottle decoders. Byte 0 picks the form: binary in dialect 3 or 4, text, or the
// Vector / Matrix / PointCloud readers. Whatever decodes must survive a round trip.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz_support.h"
#include "vtloc/ports/bottle.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/sig_types.h"

using namespace vtloc::ports;

using vtloc::ports::fuzz::check;
using vtloc::ports::fuzz::limits;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::string_view in(reinterpret_cast<const char*>(data) + 1, size - 1);
  const int mode = data[0] % 6;
  try {
    if (mode == 0 || mode == 1) {
      Dialect d = mode == 0 ? Dialect::yarp3 : Dialect::yarp4;
      std::size_t used = 0;
      Bottle b = Bottle::fromBinary(in, d, limits(), &used);
      check(used <= in.size());
      Bottle again = Bottle::fromBinary(b.toBinary(d), d, limits());
      // 3.x has no vocab64 (it is cut to 4 characters), so only 4.x must be exact.
      if (d == Dialect::yarp4) check(again == b);
      (void)b.toString();
    } else if (mode == 2) {
      try {
        // YARP 3.12.3's token rules: no round trip (its quirks lose information), no crash.
        Bottle b3 = Bottle::fromString(in, Dialect::yarp3, limits());
        (void)b3.toString();
        (void)Bottle::fromBinary(b3.toBinary(Dialect::yarp3), Dialect::yarp3, limits());
      } catch (const ParseError&) {
      }
      Bottle b = Bottle::fromString(in, Dialect::yarp4, limits());
      check(Bottle::fromString(b.toString(), Dialect::yarp4, limits()) == b);
      check(Bottle::fromBinary(b.toBinary(Dialect::yarp4), Dialect::yarp4, limits()) == b);
      (void)bottle_text_needs_more(in);
    } else if (mode == 3) {
      Vector v;
      read_wire(v, in, Dialect::yarp3, limits());
    } else if (mode == 4) {
      Matrix m;
      read_wire(m, in, Dialect::yarp4, limits());
      std::string out;
      write_wire(m, out, Dialect::yarp4);
    } else {
      PointCloudXYZ c;
      read_wire(c, in, Dialect::yarp4, limits());
      std::string out;
      write_wire(c, out, Dialect::yarp4);
      check(out.size() == in.size());
    }
  } catch (const ParseError&) {
  }
  return 0;
}
