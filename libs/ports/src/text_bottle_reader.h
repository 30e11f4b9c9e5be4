#pragma once
// Reading one text-carrier Bottle from a stream: a line, then more lines while the Bottle is
// incomplete (BottleTextScanner: linear in the message), at most `max_bytes` in all.
#include <cstddef>
#include <string>

#include "vtloc/ports/tcp_stream.h"

namespace vtloc::ports {

/// Throws ProtocolError past max_bytes (and what TcpStream::read_line throws).
std::string read_text_bottle(TcpStream& s, std::size_t max_bytes);

}  // namespace vtloc::ports
