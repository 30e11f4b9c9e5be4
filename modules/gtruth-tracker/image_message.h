#pragma once
// What arrives on image:i: a camera image as ImageOf<PixelRgb> (other 8-bit colour and grey
// codes converted by the port layer), or the reason it could not be read, so that the module
// logs bad images at its own rate and counts them instead of the port layer's one line per
// message.
#include <optional>
#include <string>
#include <string_view>

#include "vtloc/ports/image.h"

namespace vtloc::gtruth_tracker {

struct ImageMessage {
  std::optional<ports::ImageRgb> image;
  std::string error;  // non-empty when the message was not an image this tracker can use
};

void read_wire(ImageMessage& m, std::string_view bytes, ports::Dialect d,
               const ports::BottleLimits& limits);
void write_wire(const ImageMessage& m, std::string& out, ports::Dialect d);

}  // namespace vtloc::gtruth_tracker
