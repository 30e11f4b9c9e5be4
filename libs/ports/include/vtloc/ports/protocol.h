#pragma once
// YARP connection framing (protocol reference §2): carrier magic, sender name, the index
// that precedes every tcp message, port-command headers and acks. Pure byte functions, so
// that they can be unit-tested and fuzzed without sockets.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vtloc::ports {

enum class Carrier : std::uint8_t { tcp, fast_tcp, text, text_ack, name_server };

std::string_view carrier_name(Carrier c);
std::optional<Carrier> carrier_from_name(std::string_view name);  // tcp fast_tcp text text_ack
bool carrier_has_acks(Carrier c);                                 // tcp, text_ack
bool carrier_is_text(Carrier c);                                  // text, text_ack

inline constexpr std::size_t kMagicSize = 8;
std::string carrier_magic(Carrier c);  // the first 8 bytes a sender writes
// The carrier named by the first 8 bytes of a connection, or nullopt (udp, mcast, http, ...).
std::optional<Carrier> carrier_from_magic(std::string_view first8);

// tcp/fast_tcp sender specifier: int32 strlen(name)+1, name, NUL.
std::string encode_sender_name(std::string_view name);
// The receiver caps the length at 1000 (minimum 1); the name is the text up to the first
// NUL, without carrier modifiers (text after a space).
std::size_t sender_name_length(std::string_view four_bytes);
std::string decode_sender_name(std::string_view bytes);

// Receiver's reply to a tcp header: YA, int32 (its local TCP port), RP.
std::string encode_header_reply(int local_port);
bool is_header_reply(std::string_view eight);  // YA .... RP

// ---- the index (§2.3)
inline constexpr std::size_t kIndexPrefixSize = 18;  // marker (8) + NB NR + 8 x FF
struct IndexPrefix {
  std::uint8_t blocks = 0;
  std::uint8_t replies = 0;
  std::size_t lengths_bytes() const { return 4u * (blocks + replies); }
};
std::string encode_index(const std::vector<std::size_t>& block_lengths);  // NR = 1, reply length 0
// Throws ProtocolError when the marker is not YA 10 RP.
IndexPrefix parse_index_prefix(std::string_view first18);
// Sum of the NB+NR int32 lengths; throws ProtocolError on negative values or a sum > max.
std::size_t parse_index_lengths(std::string_view lengths, std::size_t max_total);

// ---- port-command header (§2.4)
struct PortCommand {
  char ch = 0;       // 'D', 'd', 'q', 'a', '/', ...: the command character
  std::string text;  // the full command string ("D 7 12.5"), or the single character
  bool wants_reply() const { return ch == 'd'; }
  // For "D <env>" / "d <env>": the envelope text (text[2:]), else "".
  std::string envelope() const;
};
std::string encode_port_command(char ch);                     // 8 bytes, CH != 0
std::string encode_port_command_text(std::string_view text);  // CH = 0 and a NUL-terminated string
// Parses a command header at the start of a message payload; `consumed` gets its size.
// Throws ProtocolError on a missing '~' or a string longer than the payload.
PortCommand parse_port_command(std::string_view payload, std::size_t& consumed);

// ---- acks (§2.6)
inline constexpr std::size_t kAckSize = 8;
std::string encode_ack();
// The count of extra bytes following an ack (YARP sends 0); nullopt if not an ack.
std::optional<std::int32_t> parse_ack(std::string_view eight);

// A whole data message: index + command header + object bytes (the wire form of one write).
struct FramedMessage {
  std::string head;  // index + command header
  std::string_view body;
};
FramedMessage frame_message(std::string_view command_header, std::string_view object);
// The "q" message that closes a connection (one block: the command header only).
std::string encode_quit_message();

}  // namespace vtloc::ports
