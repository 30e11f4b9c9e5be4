// Connection framing against the reference vectors (§2.2-2.8, §8 F).
#include "vtloc/ports/protocol.h"

#include <gtest/gtest.h>

#include "hex.h"
#include "vtloc/ports/errors.h"

using namespace vtloc::ports;
using vtloc::ports::test::hex;
using vtloc::ports::test::to_hex;

TEST(Protocol, CarrierMagic) {
  EXPECT_EQ(to_hex(carrier_magic(Carrier::tcp)), "59 41 E4 1E 00 00 52 50");
  EXPECT_EQ(to_hex(carrier_magic(Carrier::fast_tcp)), "59 41 64 1E 00 00 52 50");
  EXPECT_EQ(carrier_from_magic(hex("59 41 E4 1E 00 00 52 50")), Carrier::tcp);
  EXPECT_EQ(carrier_from_magic(hex("59 41 64 1E 00 00 52 50")), Carrier::fast_tcp);
  EXPECT_EQ(carrier_from_magic("CONNECT "), Carrier::text);
  EXPECT_EQ(carrier_from_magic("CONNACK "), Carrier::text_ack);
  EXPECT_EQ(carrier_from_magic("NAME_SER"), Carrier::name_server);
  EXPECT_EQ(carrier_from_magic(hex("59 41 61 1E 00 00 52 50")), std::nullopt);  // udp
  EXPECT_EQ(carrier_from_magic(hex("59 41 62 1E 00 00 52 50")), std::nullopt);  // mcast
  EXPECT_EQ(carrier_from_magic("GET / HT"), std::nullopt);
  EXPECT_EQ(carrier_from_magic("LOCALITY"), std::nullopt);
  // Hostile codes at the int32 extremes (found by fuzz_handshake: must not overflow).
  EXPECT_EQ(carrier_from_magic(hex("59 41 00 00 00 80 52 50")), std::nullopt);
  EXPECT_EQ(carrier_from_magic(hex("59 41 FF FF FF 7F 52 50")), std::nullopt);
}

TEST(Protocol, SenderSpecifierAndHeaderReply) {
  // (cap) /w connects to /r listening on 10100.
  EXPECT_EQ(to_hex(carrier_magic(Carrier::tcp) + encode_sender_name("/w")),
            "59 41 E4 1E 00 00 52 50 03 00 00 00 2F 77 00");
  EXPECT_EQ(to_hex(encode_header_reply(10100)), "59 41 74 27 00 00 52 50");
  EXPECT_EQ(to_hex(encode_sender_name("anon_rpc")), "09 00 00 00 61 6E 6F 6E 5F 72 70 63 00");
  EXPECT_EQ(sender_name_length(hex("03 00 00 00")), 3u);
  EXPECT_EQ(sender_name_length(hex("FF FF FF 7F")), 1000u);
  EXPECT_EQ(sender_name_length(hex("00 00 00 80")), 1u);
  EXPECT_EQ(decode_sender_name(std::string("/w (send portmonitor)\0", 22)), "/w");
}

TEST(Protocol, IndexAndCommands) {
  // IDX(8,26) of the "hello world" write in §8 C.
  EXPECT_EQ(
      to_hex(encode_index({8, 26})),
      "59 41 0A 00 00 00 52 50 02 01 FF FF FF FF FF FF FF FF 08 00 00 00 1A 00 00 00 00 00 00 00");
  IndexPrefix ip = parse_index_prefix(hex("59 41 0A 00 00 00 52 50 02 01 FF FF FF FF FF FF FF FF"));
  EXPECT_EQ(ip.blocks, 2);
  EXPECT_EQ(ip.replies, 1);
  EXPECT_EQ(parse_index_lengths(hex("08 00 00 00 1A 00 00 00 00 00 00 00"), 1000), 34u);
  EXPECT_THROW(parse_index_lengths(hex("08 00 00 00 1A 00 00 00 00 00 00 00"), 33), ProtocolError);
  EXPECT_THROW(parse_index_lengths(hex("FF FF FF FF"), 1000), ProtocolError);
  EXPECT_THROW(parse_index_prefix(hex("59 41 0B 00 00 00 52 50 02 01 FF FF FF FF FF FF FF FF")),
               ProtocolError);

  EXPECT_EQ(to_hex(encode_port_command('D')), "00 00 00 00 7E 44 00 01");
  EXPECT_EQ(to_hex(encode_port_command('d')), "00 00 00 00 7E 64 00 01");
  EXPECT_EQ(to_hex(encode_port_command('a')), "00 00 00 00 7E 61 00 01");
  EXPECT_EQ(to_hex(encode_port_command_text("D 7 12.5")),
            "09 00 00 00 7E 00 00 01 44 20 37 20 31 32 2E 35 00");
  EXPECT_EQ(to_hex(encode_port_command_text("q")), "02 00 00 00 7E 00 00 01 71 00");
  EXPECT_EQ(
      to_hex(encode_quit_message()),
      "59 41 0A 00 00 00 52 50 01 01 FF FF FF FF FF FF FF FF 0A 00 00 00 00 00 00 00 02 00 00 "
      "00 7E 00 00 01 71 00");
  EXPECT_EQ(to_hex(encode_ack()), "59 41 00 00 00 00 52 50");
  EXPECT_EQ(parse_ack(hex("59 41 00 00 00 00 52 50")), 0);
  EXPECT_EQ(parse_ack(hex("00 01 00 00 00 00 00 00")), std::nullopt);
}

TEST(Protocol, ParsePortCommand) {
  std::size_t used = 0;
  PortCommand c =
      parse_port_command(hex("09 00 00 00 7E 00 00 01 44 20 37 20 31 32 2E 35 00 AA"), used);
  EXPECT_EQ(c.ch, 'D');
  EXPECT_EQ(c.text, "D 7 12.5");
  EXPECT_EQ(c.envelope(), "7 12.5");
  EXPECT_EQ(used, 17u);
  c = parse_port_command(hex("00 00 00 00 7E 64 00 01"), used);
  EXPECT_TRUE(c.wants_reply());
  EXPECT_EQ(used, 8u);
  c = parse_port_command(hex("03 00 00 00 7E 00 00 01 64 6F 00"), used);  // legacy "do"
  EXPECT_TRUE(c.wants_reply());
  EXPECT_THROW(parse_port_command(hex("00 00 00 00 7F 64 00 01"), used), ProtocolError);
  EXPECT_THROW(parse_port_command(hex("FF 00 00 00 7E 00 00 01 44"), used), ProtocolError);
  EXPECT_THROW(parse_port_command(hex("00 00 00"), used), ProtocolError);
}

TEST(Protocol, EnvelopeMessageGolden) {
  // (cap) A BufferedPort writes Bottle "hi" with Stamp(7, 12.5).
  std::string object = hex("04 01 00 00 01 00 00 00 02 00 00 00 68 69");
  FramedMessage m = frame_message(encode_port_command_text("D 7 12.5"), object);
  EXPECT_EQ(
      to_hex(m.head + std::string(m.body)),
      "59 41 0A 00 00 00 52 50 02 01 FF FF FF FF FF FF FF FF 11 00 00 00 0E 00 00 00 00 00 00 "
      "00 09 00 00 00 7E 00 00 01 44 20 37 20 31 32 2E 35 00 04 01 00 00 01 00 00 00 02 00 00 "
      "00 68 69");
}
