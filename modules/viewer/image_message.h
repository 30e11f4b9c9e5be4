#pragma once
// image:i's payload: the message's bytes as they came, decoded by the module (ImageRgb, with
// its own size limit) so that a malformed or oversized image is counted and logged there,
// rate-limited, instead of only by the port layer.
#include <string>
#include <string_view>

#include "vtloc/ports/bottle.h"

namespace vtloc::viewer {

struct RawImageMessage {
  std::string bytes;
  ports::Dialect dialect{};
};

void write_wire(const RawImageMessage& m, std::string& out, ports::Dialect d);
void read_wire(RawImageMessage& m, std::string_view bytes, ports::Dialect d,
               const ports::BottleLimits& limits);

}  // namespace vtloc::viewer
