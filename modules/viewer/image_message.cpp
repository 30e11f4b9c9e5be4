#include "image_message.h"

namespace vtloc::viewer {

void write_wire(const RawImageMessage& m, std::string& out, ports::Dialect) { out += m.bytes; }

void read_wire(RawImageMessage& m, std::string_view bytes, ports::Dialect d,
               const ports::BottleLimits&) {
  m.bytes.assign(bytes);  // the port has already refused what exceeds its max_message_bytes
  m.dialect = d;
}

}  // namespace vtloc::viewer
