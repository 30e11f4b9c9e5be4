// Fuzzes the image decoder (image.h). Byte 0 picks the reader: the generic Image, ImageOf<
// PixelRgb>, <PixelMono> or <PixelFloat>, or the text form (Bottle text, as a text carrier
// delivers it, then the generic reader); and the dialect. Only ParseError may come out;
// whatever decodes must write again and decode to the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fuzz_support.h"
#include "vtloc/ports/bottle.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/image.h"

using namespace vtloc::ports;

using vtloc::ports::fuzz::check;
using vtloc::ports::fuzz::limits;

namespace {
// Decodes `bytes` as T, then checks that writing and decoding again is stable.
template <typename T>
void round_trip(std::string_view bytes, Dialect d) {
  T image;
  read_wire(image, bytes, d, limits());
  std::string once;
  write_wire(image, once, d);
  T again;
  read_wire(again, once, d, limits());
  std::string twice;
  write_wire(again, twice, d);
  check(once == twice);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::string_view in(reinterpret_cast<const char*>(data) + 1, size - 1);
  const Dialect d = data[0] / 5 % 2 == 0 ? Dialect::yarp3 : Dialect::yarp4;
  try {
    switch (data[0] % 5) {
      case 0: {
        round_trip<Image>(in, d);
        Image image;
        read_wire(image, in, d, limits());
        check(image.bytes.size() == image.row_bytes() * static_cast<std::size_t>(image.height));
        break;
      }
      case 1:
        round_trip<ImageRgb>(in, d);
        break;
      case 2:
        round_trip<ImageMono>(in, d);
        break;
      case 3:
        round_trip<ImageFloat>(in, d);
        break;
      default:
        round_trip<Image>(Bottle::fromString(in, d, limits()).toBinary(d), d);
        break;
    }
  } catch (const ParseError&) {
  }
  return 0;
}
