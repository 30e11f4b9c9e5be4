// Binary Bottles against the golden byte vectors of the protocol reference (§4.2), both dialects.
#include <gtest/gtest.h>

#include "hex.h"
#include "vtloc/ports/bottle.h"
#include "vtloc/ports/errors.h"

using namespace vtloc::ports;
using vtloc::ports::test::hex;
using vtloc::ports::test::to_hex;

namespace {

struct Golden {
  const char* text;
  const char* v4;
  const char* v3;  // nullptr: same as v4
};

const Golden kGolden[] = {
    {"hello world", "04 01 00 00 02 00 00 00 05 00 00 00 68 65 6C 6C 6F 05 00 00 00 77 6F 72 6C 64",
     nullptr},
    {"10 20 30 40", "01 01 00 00 04 00 00 00 0A 00 00 00 14 00 00 00 1E 00 00 00 28 00 00 00",
     nullptr},
    {"[go] (10 20 30 40)",
     "00 01 00 00 02 00 00 00 09 00 00 00 67 6F 00 00 01 01 00 00 04 00 00 00 0A 00 00 00 14 00 00 "
     "00 1E 00 00 00 28 00 00 00",
     nullptr},
    {"1.5 2.5", "14 01 00 00 02 00 00 00 00 00 00 00 00 00 F8 3F 00 00 00 00 00 00 04 40",
     "0A 01 00 00 02 00 00 00 00 00 00 00 00 00 F8 3F 00 00 00 00 00 00 04 40"},
    {"[bye]", "09 01 00 00 01 00 00 00 62 79 65 00", nullptr},
    {"quit", "04 01 00 00 01 00 00 00 04 00 00 00 71 75 69 74", nullptr},
    {"{1 2 255}", "0C 01 00 00 01 00 00 00 03 00 00 00 01 02 FF", nullptr},
    {"(1 2) (a b)",
     "00 01 00 00 02 00 00 00 01 01 00 00 02 00 00 00 01 00 00 00 02 00 00 00 04 01 00 00 02 00 00 "
     "00 01 00 00 00 61 01 00 00 00 62",
     nullptr},
    {"true false null", "09 01 00 00 03 00 00 00 31 00 00 00 00 00 00 00 6E 75 6C 6C", nullptr},
    {"5000000000", "11 01 00 00 01 00 00 00 00 F2 05 2A 01 00 00 00", nullptr},
    {"[senddata]", "12 01 00 00 01 00 00 00 73 65 6E 64 64 61 74 61",
     "09 01 00 00 01 00 00 00 73 65 6E 64"},
    {"1 2.5 [ok] (a b) {1 2} \"x y\"",
     "00 01 00 00 06 00 00 00 01 00 00 00 01 00 00 00 14 00 00 00 00 00 00 00 00 00 04 40 09 00 00 "
     "00 6F 6B 00 00 04 01 00 00 02 00 00 00 01 00 00 00 61 01 00 00 00 62 0C 00 00 00 02 00 00 00 "
     "01 02 04 00 00 00 03 00 00 00 78 20 79",
     "00 01 00 00 06 00 00 00 01 00 00 00 01 00 00 00 0A 00 00 00 00 00 00 00 00 00 04 40 09 00 00 "
     "00 6F 6B 00 00 04 01 00 00 02 00 00 00 01 00 00 00 61 01 00 00 00 62 0C 00 00 00 02 00 00 00 "
     "01 02 04 00 00 00 03 00 00 00 78 20 79"},
};

}  // namespace

TEST(BottleBinary, GoldenVectorsBothDialects) {
  for (const Golden& g : kGolden) {
    for (Dialect d : {Dialect::yarp3, Dialect::yarp4}) {
      SCOPED_TRACE(std::string(g.text) + (d == Dialect::yarp3 ? " (3.x)" : " (4.x)"));
      std::string expected = hex(d == Dialect::yarp3 && g.v3 ? g.v3 : g.v4);
      Bottle b = Bottle::fromString(g.text, d);
      EXPECT_EQ(to_hex(b.toBinary(d)), to_hex(expected));
      Bottle back = Bottle::fromBinary(expected, d);
      EXPECT_EQ(back, b);
    }
  }
}

TEST(BottleBinary, SmallIntegerAndFloat32Types) {
  Bottle b;
  b.addInt8(5);
  b.addInt16(-2);
  b.addInt64(7);
  b.addFloat32(1.5f);
  const char* v4 =
      "00 01 00 00 04 00 00 00 20 00 00 00 05 40 00 00 00 FE FF 11 00 00 00 07 00 00 00 00 00 00 "
      "00 "
      "0A 00 00 00 00 00 C0 3F";
  const char* v3 =
      "00 01 00 00 04 00 00 00 20 00 00 00 05 40 00 00 00 FE FF 11 00 00 00 07 00 00 00 00 00 00 "
      "00 "
      "80 00 00 00 00 00 C0 3F";
  EXPECT_EQ(to_hex(b.toBinary(Dialect::yarp4)), to_hex(hex(v4)));
  EXPECT_EQ(to_hex(b.toBinary(Dialect::yarp3)), to_hex(hex(v3)));
  EXPECT_EQ(Bottle::fromBinary(hex(v4), Dialect::yarp4), b);
  EXPECT_EQ(Bottle::fromBinary(hex(v3), Dialect::yarp3), b);
}

TEST(BottleBinary, EmptyBottleAndEmbeddedNul) {
  EXPECT_EQ(to_hex(Bottle().toBinary()), "00 01 00 00 00 00 00 00");
  Bottle b;
  b.addString(std::string("a\0b", 3));
  EXPECT_EQ(to_hex(b.toBinary()), "04 01 00 00 01 00 00 00 03 00 00 00 61 00 62");
  EXPECT_EQ(Bottle::fromBinary(b.toBinary()), b);
}

TEST(BottleBinary, TrailingNulIsKeptForExactRoundTrips) {
  Bottle b = Bottle::fromBinary(hex("04 01 00 00 01 00 00 00 03 00 00 00 68 69 00"));
  EXPECT_EQ(b.get(0).asString(), std::string("hi\0", 3));
  EXPECT_EQ(to_hex(b.toBinary()), "04 01 00 00 01 00 00 00 03 00 00 00 68 69 00");
}

TEST(BottleBinary, UnambiguousTagsDecodeInEitherDialect) {
  // Tag 20 only exists as float64 (4.x) and 128 only as float32 (3.x).
  Bottle f64 =
      Bottle::fromBinary(hex("14 01 00 00 01 00 00 00 00 00 00 00 00 00 04 40"), Dialect::yarp3);
  EXPECT_EQ(f64.get(0).asFloat64(), 2.5);
  Bottle f32 = Bottle::fromBinary(hex("80 01 00 00 01 00 00 00 00 00 C0 3F"), Dialect::yarp4);
  EXPECT_TRUE(f32.get(0).isFloat32());
  EXPECT_EQ(f32.get(0).asFloat64(), 1.5);
}

TEST(BottleBinary, DictRoundTrip) {
  Bottle pairs = Bottle::fromString("(a 1) (b \"two\")");
  Bottle b;
  b.add(Value::makeDict(pairs));
  std::string bytes = b.toBinary();
  // Top tag is un-specialized (dict tags have the list bit), item tag 768, then a full Bottle.
  EXPECT_EQ(to_hex(bytes.substr(0, 12)), "00 01 00 00 01 00 00 00 00 03 00 00");
  Bottle back = Bottle::fromBinary(bytes);
  ASSERT_TRUE(back.get(0).isDict());
  EXPECT_EQ(back, b);
}

TEST(BottleBinary, MalformedInputThrows) {
  EXPECT_THROW(Bottle::fromBinary(hex("04 01 00")), ParseError);                 // truncated
  EXPECT_THROW(Bottle::fromBinary(hex("05 00 00 00 00 00 00 00")), ParseError);  // not a list
  EXPECT_THROW(Bottle::fromBinary(hex("00 01 00 00 01 00 00 00 63 00 00 00")),
               ParseError);                                                      // tag 99
  EXPECT_THROW(Bottle::fromBinary(hex("00 01 00 00 FF FF FF FF")), ParseError);  // count < 0
  // Huge count with little data: rejected before allocating anything.
  EXPECT_THROW(Bottle::fromBinary(hex("01 01 00 00 FF FF FF 7F 01 00 00 00")), ParseError);
  // String longer than the input.
  EXPECT_THROW(Bottle::fromBinary(hex("04 01 00 00 01 00 00 00 FF FF 00 00 61")), ParseError);
  // Trailing garbage.
  EXPECT_THROW(Bottle::fromBinary(hex("00 01 00 00 00 00 00 00 00")), ParseError);
  try {
    Bottle::fromBinary(hex("00 01 00 00 01 00 00 00 63 00 00 00"));
  } catch (const ParseError& e) {
    EXPECT_EQ(e.offset(), 8u);
    EXPECT_NE(std::string(e.what()).find("unrecognized object code 99"), std::string::npos);
  }
}

TEST(BottleBinary, DepthAndSizeLimits) {
  Bottle b;
  Bottle* cur = &b;
  for (int i = 0; i < 80; ++i) cur = &cur->addList();
  cur->addInt32(1);
  std::string bytes = b.toBinary();
  EXPECT_THROW(Bottle::fromBinary(bytes), ParseError);
  BottleLimits roomy;
  roomy.max_depth = 100;
  EXPECT_EQ(Bottle::fromBinary(bytes, default_dialect(), roomy), b);
  BottleLimits tiny;
  tiny.max_bytes = 16;
  EXPECT_THROW(
      Bottle::fromBinary(Bottle::fromString("hello world").toBinary(), default_dialect(), tiny),
      ParseError);
}

TEST(BottleBinary, ConsumedReportsLength) {
  std::string bytes = Bottle::fromString("[bye]").toBinary() + "extra";
  std::size_t used = 0;
  Bottle b = Bottle::fromBinary(bytes, default_dialect(), {}, &used);
  EXPECT_EQ(used, 12u);
  EXPECT_EQ(b.toString(), "[bye]");
}
