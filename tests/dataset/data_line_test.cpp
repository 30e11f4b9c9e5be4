// data.log lines against text written by hand from yarpdatadumper's rules (YARP 3.12.3,
// src/commands/yarpdatadumper/main.cpp): "<seq> <stamps> <Bottle text>\n", stamps "%.6f", tx
// before rx, -1 without an envelope; and read back with the player's rule (the line is one
// Bottle; the message is what follows the stamps).
#include "vtloc/dataset/data_line.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vd = vtloc::dataset;
namespace vp = vtloc::ports;

namespace {

std::string line_for(vd::StampFlags flags, std::optional<vp::Stamp> envelope, double rx,
                     const std::string& text) {
  return vd::format_data_line(vd::line_stamps(flags, envelope, rx), text);
}

}  // namespace

TEST(DataLine, DefaultFlagsWriteTheSendersTimeWithAnEnvelope) {
  EXPECT_EQ(line_for({}, vp::Stamp{7, 12.5}, 99.0, "1 2 3"), "7 12.500000 1 2 3\n");
}

TEST(DataLine, DefaultFlagsWriteTheReceiversTimeAndMinusOneWithoutAnEnvelope) {
  EXPECT_EQ(line_for({}, std::nullopt, 1712345678.25, "(0.1 0.2)"),
            "-1 1712345678.250000 (0.1 0.2)\n");
}

TEST(DataLine, RxTimeFlagWritesTheReceiversTimeEvenWithAnEnvelope) {
  EXPECT_EQ(line_for({.rx_time = true}, vp::Stamp{3, 10.0}, 11.000001, "x"), "3 11.000001 x\n");
}

TEST(DataLine, BothFlagsWriteTxThenRx) {
  EXPECT_EQ(line_for({.rx_time = true, .tx_time = true}, vp::Stamp{3, 10.0}, 10.00025, "1"),
            "3 10.000000 10.000250 1\n");
}

TEST(DataLine, TxTimeWithoutAnEnvelopeWritesAZeroTxAndTheRx) {
  EXPECT_EQ(line_for({.tx_time = true}, std::nullopt, 5.0, "1"), "-1 0.000000 5.000000 1\n");
}

TEST(DataLine, AnEmptyMessageKeepsTheSpaceAfterTheStamp) {
  EXPECT_EQ(line_for({}, vp::Stamp{3, 12.5}, 0.0, ""), "3 12.500000 \n");
}

TEST(DataLine, StampsAreRoundedToMicroseconds) {
  EXPECT_EQ(vd::format_stamp(1.0000004), "1.000000");
  EXPECT_EQ(vd::format_stamp(1.0000006), "1.000001");
  EXPECT_EQ(vd::format_stamp(-2.5), "-2.500000");
}

TEST(DataLine, TheMessageIsTheBottlesText) {
  vp::Bottle b;
  b.addString("hello world");
  b.addString("say \"hi\"");
  vp::Bottle& l = b.addList();
  l.addInt32(1);
  l.addList().addString("x");
  // What YARP's Bottle::toString prints: quotes where needed, \" inside, lists in brackets.
  EXPECT_EQ(line_for({}, vp::Stamp{0, 1.0}, 0.0, b.toString()),
            "0 1.000000 \"hello world\" \"say \\\"hi\\\"\" (1 (x))\n");
}

TEST(DataLineParse, ListsAfterOneStamp) {
  const vd::DataRecord r = vd::parse_data_line("5 1712345678.123456 (1.5 2.5 3.5) (4 5 6)", 1);
  EXPECT_EQ(r.seq, 5);
  ASSERT_EQ(r.stamps.size(), 1u);
  EXPECT_DOUBLE_EQ(r.stamps[0], 1712345678.123456);
  ASSERT_EQ(r.message.size(), 2u);
  ASSERT_TRUE(r.message.get(0).isList());
  EXPECT_DOUBLE_EQ(r.message.get(0).asList()->get(2).asFloat64(), 3.5);
  EXPECT_EQ(r.message.get(1).asList()->get(0).asInt32(), 4);
}

TEST(DataLineParse, StringsWithSpacesAndQuotesAndNestedLists) {
  const vd::DataRecord r = vd::parse_data_line(
      R"(-1 1712345678.000001 "hello world" "a \"quoted\" word" (nested (list "x y") 7))", 1);
  EXPECT_EQ(r.seq, -1);
  ASSERT_EQ(r.message.size(), 3u);
  EXPECT_EQ(r.message.get(0).asString(), "hello world");
  EXPECT_EQ(r.message.get(1).asString(), "a \"quoted\" word");
  const vp::Bottle* nested = r.message.get(2).asList();
  ASSERT_NE(nested, nullptr);
  ASSERT_EQ(nested->size(), 3u);
  EXPECT_EQ(nested->get(0).asString(), "nested");
  EXPECT_EQ(nested->get(1).asList()->get(1).asString(), "x y");
  EXPECT_EQ(nested->get(2).asInt32(), 7);
}

TEST(DataLineParse, TwoStampColumnsAreNotPartOfTheMessage) {
  const vd::DataRecord r = vd::parse_data_line("2 10.000000 10.000250 1 2", 2);
  ASSERT_EQ(r.stamps.size(), 2u);
  EXPECT_DOUBLE_EQ(r.stamps[1], 10.00025);
  EXPECT_EQ(r.message.toString(), "1 2");
}

TEST(DataLineParse, EmptyMessageAndCarriageReturn) {
  EXPECT_TRUE(vd::parse_data_line("3 12.500000 ", 1).message.empty());
  EXPECT_EQ(vd::parse_data_line("3 12.500000 9\r", 1).message.toString(), "9");
}

TEST(DataLineParse, BadLinesSayWhy) {
  auto reason = [](const std::string& line, std::size_t columns = 1) {
    try {
      vd::parse_data_line(line, columns);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(parsed)");
  };
  EXPECT_NE(reason("").find("empty"), std::string::npos);
  EXPECT_NE(reason("abc 1.0 2").find("sequence number"), std::string::npos);
  EXPECT_NE(reason("4").find("missing time stamp 1"), std::string::npos);
  EXPECT_NE(reason("4 1.0", 2).find("missing time stamp 2"), std::string::npos);
  EXPECT_NE(reason("4 x 1").find("not a number"), std::string::npos);
  EXPECT_NE(reason("4 1.0 (1 2").find("not Bottle text"), std::string::npos);
  EXPECT_NE(reason("4 1.0 \"open").find("not Bottle text"), std::string::npos);
}
