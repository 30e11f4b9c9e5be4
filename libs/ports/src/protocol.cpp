#include "vtloc/ports/protocol.h"

#include <cstring>

#include "vtloc/ports/byte_order.h"
#include "vtloc/ports/errors.h"

namespace vtloc::ports {
namespace {

std::string yaRp(std::int32_t v) {
  std::string s = "YA";
  put_i32(s, v);
  s += "RP";
  return s;
}

bool looks_yarp(std::string_view s) {
  return s.size() == 8 && s[0] == 'Y' && s[1] == 'A' && s[6] == 'R' && s[7] == 'P';
}

}  // namespace

std::string_view carrier_name(Carrier c) {
  switch (c) {
    case Carrier::tcp:
      return "tcp";
    case Carrier::fast_tcp:
      return "fast_tcp";
    case Carrier::text:
      return "text";
    case Carrier::text_ack:
      return "text_ack";
    case Carrier::name_server:
      return "name_ser";
  }
  return "?";
}

std::optional<Carrier> carrier_from_name(std::string_view n) {
  if (n == "tcp") return Carrier::tcp;
  if (n == "fast_tcp") return Carrier::fast_tcp;
  if (n == "text") return Carrier::text;
  if (n == "text_ack") return Carrier::text_ack;
  return std::nullopt;
}

bool carrier_has_acks(Carrier c) { return c == Carrier::tcp || c == Carrier::text_ack; }
bool carrier_is_text(Carrier c) { return c == Carrier::text || c == Carrier::text_ack; }

std::string carrier_magic(Carrier c) {
  switch (c) {
    case Carrier::tcp:
      return yaRp(7777 + 3 + 128);
    case Carrier::fast_tcp:
      return yaRp(7777 + 3);
    case Carrier::text:
      return "CONNECT ";
    case Carrier::text_ack:
      return "CONNACK ";
    case Carrier::name_server:
      return "NAME_SER";
  }
  return {};
}

std::optional<Carrier> carrier_from_magic(std::string_view m) {
  if (m.size() != kMagicSize) return std::nullopt;
  if (m == "CONNECT ") return Carrier::text;
  if (m == "CONNACK ") return Carrier::text_ack;
  if (m == "NAME_SER") return Carrier::name_server;
  if (!looks_yarp(m)) return std::nullopt;
  // In 64 bits: a hostile header near INT32_MIN must not overflow.
  std::int64_t code = std::int64_t{get_i32(m.data() + 2)} - 7777;
  if (code < 0 || code % 16 != 3) return std::nullopt;  // udp (2), mcast (1), ...
  if (code & 128) return Carrier::tcp;
  if (code == 3) return Carrier::fast_tcp;
  return std::nullopt;
}

std::string encode_sender_name(std::string_view name) {
  std::string s;
  put_i32(s, static_cast<std::int32_t>(name.size() + 1));
  s += name;
  s.push_back('\0');
  return s;
}

std::size_t sender_name_length(std::string_view four) {
  std::int32_t len = get_i32(four.data());
  if (len < 1) return 1;
  if (len > 1000) return 1000;
  return static_cast<std::size_t>(len);
}

std::string decode_sender_name(std::string_view bytes) {
  std::size_t nul = bytes.find('\0');
  std::string_view s = bytes.substr(0, nul);
  std::size_t sp = s.find(' ');
  return std::string(s.substr(0, sp));
}

std::string encode_header_reply(int local_port) { return yaRp(local_port); }
bool is_header_reply(std::string_view eight) { return looks_yarp(eight); }

std::string encode_index(const std::vector<std::size_t>& blocks) {
  std::string s = yaRp(10);
  s.push_back(static_cast<char>(blocks.size()));
  s.push_back(1);
  s.append(8, '\xFF');
  for (std::size_t b : blocks) put_i32(s, static_cast<std::int32_t>(b));
  put_i32(s, 0);
  return s;
}

IndexPrefix parse_index_prefix(std::string_view p) {
  if (p.size() < kIndexPrefixSize || !looks_yarp(p.substr(0, 8)) || get_i32(p.data() + 2) != 10)
    throw ProtocolError("bad message index (expected YA 10 RP)");
  IndexPrefix ip;
  ip.blocks = static_cast<std::uint8_t>(p[8]);
  ip.replies = static_cast<std::uint8_t>(p[9]);
  return ip;
}

std::size_t parse_index_lengths(std::string_view lengths, std::size_t max_total) {
  std::size_t total = 0;
  for (std::size_t i = 0; i + 4 <= lengths.size(); i += 4) {
    std::int32_t len = get_i32(lengths.data() + i);
    if (len < 0) throw ProtocolError("negative block length " + std::to_string(len) + " in index");
    total += static_cast<std::size_t>(len);
    if (total > max_total)
      throw ProtocolError("message of at least " + std::to_string(total) +
                          " bytes exceeds the limit of " + std::to_string(max_total));
  }
  return total;
}

std::string PortCommand::envelope() const {
  if ((ch == 'D' || ch == 'd') && text.size() > 2) return text.substr(2);
  return {};
}

std::string encode_port_command(char ch) {
  std::string s;
  put_i32(s, 0);
  s.push_back('~');
  s.push_back(ch);
  s.push_back('\0');
  s.push_back('\x01');
  return s;
}

std::string encode_port_command_text(std::string_view text) {
  std::string s;
  put_i32(s, static_cast<std::int32_t>(text.size() + 1));
  s.push_back('~');
  s.push_back('\0');
  s.push_back('\0');
  s.push_back('\x01');
  s += text;
  s.push_back('\0');
  return s;
}

PortCommand parse_port_command(std::string_view p, std::size_t& consumed) {
  if (p.size() < 8) throw ProtocolError("message too short for a port command header");
  if (p[4] != '~') throw ProtocolError("port command header lacks '~'");
  PortCommand c;
  if (p[5] != '\0') {
    c.ch = p[5];
    c.text = std::string(1, c.ch);
    consumed = 8;
    return c;
  }
  std::int32_t len = get_i32(p.data());
  if (len < 0 || static_cast<std::size_t>(len) > p.size() - 8)
    throw ProtocolError("port command string of length " + std::to_string(len) +
                        " exceeds the message");
  std::string_view s = p.substr(8, static_cast<std::size_t>(len));
  c.text = std::string(s.substr(0, s.find('\0')));
  c.ch = c.text.empty() ? '\0' : c.text[0];
  consumed = 8 + static_cast<std::size_t>(len);
  return c;
}

std::string encode_ack() { return yaRp(0); }

std::optional<std::int32_t> parse_ack(std::string_view eight) {
  if (!looks_yarp(eight)) return std::nullopt;
  return get_i32(eight.data() + 2);
}

FramedMessage frame_message(std::string_view command_header, std::string_view object) {
  FramedMessage m;
  m.head = encode_index({command_header.size(), object.size()});
  m.head += command_header;
  m.body = object;
  return m;
}

std::string encode_quit_message() {
  std::string header = encode_port_command_text("q");
  return encode_index({header.size()}) + header;
}

}  // namespace vtloc::ports
