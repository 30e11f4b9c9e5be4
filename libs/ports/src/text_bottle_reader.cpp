#include "text_bottle_reader.h"

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/errors.h"

namespace vtloc::ports {

std::string read_text_bottle(TcpStream& s, std::size_t max_bytes) {
  std::string text = s.read_line(max_bytes);
  BottleTextScanner scanner;
  scanner.feed(text);
  while (scanner.needs_more()) {
    if (text.size() >= max_bytes)
      throw ProtocolError("text message exceeds the limit of " + std::to_string(max_bytes) +
                          " bytes");
    text.push_back('\n');
    scanner.feed("\n");
    const std::string line = s.read_line(max_bytes - text.size() + 1);
    scanner.feed(line);
    text += line;
  }
  return text;
}

}  // namespace vtloc::ports
