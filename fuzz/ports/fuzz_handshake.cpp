// Fuzzes what a port parses from a peer before any Bottle: carrier magic, sender name,
// header reply, message index, port-command header and ack; and name-server request lines.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vtloc/ports/errors.h"
#include "vtloc/ports/name_server.h"
#include "vtloc/ports/protocol.h"

using namespace vtloc::ports;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view in(reinterpret_cast<const char*>(data), size);
  try {
    if (in.size() >= kMagicSize) {
      auto c = carrier_from_magic(in.substr(0, kMagicSize));
      std::string_view rest = in.substr(kMagicSize);
      if (c == Carrier::name_server) {
        static NameServer server(NameServerOptions{});  // not started: commands only
        (void)server.replyText(rest.substr(0, rest.find('\n')), "127.0.0.1");
        return 0;
      }
      if (rest.size() >= 4) {
        std::size_t n = sender_name_length(rest.substr(0, 4));
        rest.remove_prefix(4);
        (void)decode_sender_name(rest.substr(0, n));
        rest.remove_prefix(std::min(n, rest.size()));
      }
      (void)is_header_reply(rest.substr(0, 8));
      (void)parse_ack(rest.substr(0, 8));
      if (rest.size() >= kIndexPrefixSize) {
        IndexPrefix ip = parse_index_prefix(rest.substr(0, kIndexPrefixSize));
        rest.remove_prefix(kIndexPrefixSize);
        if (rest.size() >= ip.lengths_bytes()) {
          std::size_t total = parse_index_lengths(rest.substr(0, ip.lengths_bytes()), 1 << 20);
          rest.remove_prefix(ip.lengths_bytes());
          std::size_t used = 0;
          PortCommand cmd = parse_port_command(rest.substr(0, std::min(total, rest.size())), used);
          if (used > rest.size()) __builtin_trap();
          (void)cmd.envelope();
        }
      }
    }
  } catch (const ProtocolError&) {
  } catch (const ParseError&) {
  }
  return 0;
}
