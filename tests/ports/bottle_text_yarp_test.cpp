// Golden cases for the text form in the 3.x dialect, each checked against what YARP 3.12.3 does
// (BottleImpl::fromString/smartAdd, Storable.cpp Store*::fromString[Nested], and
// yarp/conf/numeric.h to_string/from_string). The general rules are in bottle_text_test.cpp;
// these are the corner cases, surprising ones included, that labs depend on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/errors.h"

using namespace vtloc::ports;

namespace {

Bottle parse3(const std::string& text) { return Bottle::fromString(text, Dialect::yarp3); }

// The single item that `text` parses to.
Value one(const std::string& text) {
  Bottle b = parse3(text);
  EXPECT_EQ(b.size(), 1u) << "text: " << text;
  return b.size() == 1 ? b.get(0) : Value();
}

void expect_int32(const std::string& text, std::int32_t v) {
  Value x = one(text);
  EXPECT_TRUE(x.isInt32()) << "text: " << text << " -> " << x.toString();
  EXPECT_EQ(x.asInt32(), v) << "text: " << text;
}

void expect_int64(const std::string& text, std::int64_t v) {
  Value x = one(text);
  EXPECT_TRUE(x.isInt64()) << "text: " << text << " -> " << x.toString();
  EXPECT_EQ(x.asInt64(), v) << "text: " << text;
}

void expect_float64(const std::string& text, double v) {
  Value x = one(text);
  EXPECT_TRUE(x.isFloat64()) << "text: " << text << " -> " << x.toString();
  EXPECT_EQ(x.asFloat64(), v) << "text: " << text;
}

void expect_string(const std::string& text, const std::string& v) {
  Value x = one(text);
  EXPECT_TRUE(x.isString()) << "text: " << text << " -> " << x.toString();
  EXPECT_EQ(x.asString(), v) << "text: " << text;
}

std::string float32_text(float f) { return Value::makeFloat32(f).toString(); }
std::string float64_text(double f) { return Value::makeFloat64(f).toString(); }

}  // namespace

// StoreInt64::fromString: strtoll(text, nullptr, 0), so a leading 0 means octal and parsing
// stops silently at the first character that does not fit.
TEST(BottleTextYarp3, IntegersUseBaseZero) {
  expect_int32("010", 8);
  expect_int32("-010", -8);
  expect_int32("08", 0);   // "0", then '8' is not octal
  expect_int32("019", 1);  // "01", then '9'
  expect_int32("0x1F", 31);
  expect_int32("-0x10", -16);
  expect_int32("0x1e5", 485);  // smartAdd: no exponent after 0x
  expect_int32("-0", 0);
  expect_int32("+5", 5);
}

// smartAdd accepts signs and 'e' anywhere in a number; with no '.'/'e' it is an integer and
// strtoll reads what it can.
TEST(BottleTextYarp3, LooseIntegerTokens) {
  expect_int32("+", 0);
  expect_int32("-", 0);
  expect_int32("1-2", 1);
  expect_int32("5+", 5);
  expect_string("+-5", "+-5");      // smartAdd: two signs in the leading run
  expect_string("1.2.3", "1.2.3");  // smartAdd: two periods
  expect_string("1a", "1a");
}

// smartAdd: hex has at most 8 digits ("we can only deal with 32bit hexadecimal").
TEST(BottleTextYarp3, HexWidth) {
  expect_int64("0xFFFFFFFF", 4294967295LL);  // 8 digits, too big for int32
  expect_string("0x123456789", "0x123456789");
  EXPECT_EQ(parse3("0x123456789").toString(), "\"0x123456789\"");  // quotedString: leading digit
}

// smartAdd reads every integer as int64 and keeps int32 when it fits; strtoll saturates.
TEST(BottleTextYarp3, IntegerWidthAndOverflow) {
  expect_int32("2147483647", 2147483647);
  expect_int64("2147483648", 2147483648LL);
  expect_int32("-2147483648", INT32_MIN);
  expect_int64("-2147483649", -2147483649LL);
  expect_int64("9223372036854775807", INT64_MAX);
  expect_int64("9223372036854775808", INT64_MAX);
  expect_int64("123456789012345678901234567890", INT64_MAX);
  expect_int64("-9223372036854775809", INT64_MIN);
}

// smartAdd picks float64 for '.', 'e'/'E', inf, -inf and nan; numeric.h from_string gives 0.0
// unless strtod consumes the whole token.
TEST(BottleTextYarp3, Floats) {
  expect_float64("1e5", 100000.0);
  expect_float64("1e", 0.0);
  expect_float64("-e5", 0.0);
  expect_float64(".5", 0.5);
  expect_float64("-.5", -0.5);
  expect_float64("5.", 5.0);
  expect_float64("1E-2", 0.01);
  expect_float64("inf", std::numeric_limits<double>::infinity());
  expect_float64("-inf", -std::numeric_limits<double>::infinity());
  expect_float64("1e999", std::numeric_limits<double>::infinity());
  Value n = one("nan");
  EXPECT_TRUE(n.isFloat64());
  EXPECT_TRUE(std::isnan(n.asFloat64()));
  // smartAdd only knows the exact words inf, -inf and nan; "." alone is not a number.
  expect_string("+inf", "+inf");
  expect_string("-nan", "-nan");
  expect_string("Inf", "Inf");
  expect_string(".", ".");
}

// BottleImpl::fromString: only separators outside (), {} and quotes end a token, and [] does
// not nest, so brackets glue words together.
TEST(BottleTextYarp3, TokenBoundaries) {
  expect_string("a(b)", "a(b)");
  expect_string("ab\"c d\"", "ab\"c d\"");  // StoreString: quotes kept, not at the start
  expect_string("x) (y", "x) (y");          // the stray ')' is balanced again by '('
  {
    // StoreList::fromStringNested drops the first and last characters: the list of "a)(b".
    Value l = one("(a)(b)");
    ASSERT_TRUE(l.isList());
    ASSERT_EQ(l.asList()->size(), 1u);
    EXPECT_EQ(l.asList()->get(0).asString(), "a)(b");
  }
  {
    // The tokens "[ab" and "cd]". StoreVocab32::fromStringNested drops the first and the last
    // character, whatever it is: "[ab" is [a].
    Bottle b = parse3("[ab cd]");
    ASSERT_EQ(b.size(), 2u);
    EXPECT_TRUE(b.get(0).isVocab32());
    EXPECT_EQ(b.get(0).asVocabCode(), 'a');
    EXPECT_EQ(b.get(1).asString(), "cd]");
    EXPECT_EQ(b.toString(), "[a] \"cd]\"");
  }
  EXPECT_EQ(one("[go").asVocabCode(), 'g');
  EXPECT_EQ(one("[a").toString(), "false");  // the empty vocab, 0
  EXPECT_EQ(one("[").toString(), "false");
  EXPECT_EQ(one("[senddata]").toString(), "[send]");
}

// Where YARP silently drops the last token (fromString never reaches a separator at nesting 0),
// vtloc throws instead, as malformed input does everywhere in libs/ports.
TEST(BottleTextYarp3, DroppedTailsThrow) {
  EXPECT_THROW(parse3("x)"), ParseError);     // YARP: an empty Bottle
  EXPECT_THROW(parse3("abc\\"), ParseError);  // YARP: the backslash escapes the final space
  EXPECT_THROW(parse3("a \"b"), ParseError);  // YARP: just "a"
  EXPECT_THROW(parse3("a {1 2"), ParseError);
  try {
    parse3("ok x) y");
    FAIL() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.offset(), 4u);
    EXPECT_NE(std::string(e.what()).find("unexpected ')'"), std::string::npos);
  }
}

// StoreString::fromStringNested: backslash escapes in quoted and bare words alike; only \n, \r
// and \0 are special.
TEST(BottleTextYarp3, StringEscapes) {
  expect_string(R"("\t")", "t");
  expect_string(R"("a\"b")", "a\"b");
  expect_string(R"(a\nb)", "a\nb");
  expect_string(R"(abc\ def)", "abc def");
  expect_string(R"("a\\b")", "a\\b");
  // A token that starts with '"' loses its first and last characters, whatever they are.
  expect_string(R"("abc"def)", "abc\"de");
  expect_string("\"true\"", "true");
  expect_string("\"null\"", "null");
}

// smartAdd turns the unescaped text true/false into vocabs unless the token was quoted;
// fromString turns the raw token null into [null].
TEST(BottleTextYarp3, BoolsFromEscapedWords) {
  Value t = one(R"(tru\e)");
  EXPECT_TRUE(t.isVocab32());
  EXPECT_EQ(t.asVocabCode(), '1');
  Value f = one("false");
  EXPECT_TRUE(f.isVocab32());
  EXPECT_EQ(f.asVocabCode(), 0);
  EXPECT_EQ(one("null").toString(), "[null]");
}

// StoreBlob::fromString: each item's asInt32(), cut to a byte; non-numbers are 0.
TEST(BottleTextYarp3, BlobBytes) {
  EXPECT_EQ(one("{1 2 256}").asBlob(), std::string("\x01\x02\x00", 3));
  EXPECT_EQ(one("{1 x}").asBlob(), std::string("\x01\x00", 2));
  EXPECT_EQ(one("{-1 1.9 0x41}").asBlob(), std::string("\xff\x01\x41", 3));
  EXPECT_EQ(one("{}").asBlob(), std::string());
}

// numeric.h to_string (StoreFloat64::toString): "%.*g" with DECIMAL_DIG, ".0" when there is no
// '.' and no 'e', except for exactly inf, -inf and nan.
TEST(BottleTextYarp3, Float64Printing) {
  ASSERT_EQ(DECIMAL_DIG, 21) << "the golden strings below are for x86-64";
  EXPECT_EQ(float64_text(3.0), "3.0");
  EXPECT_EQ(float64_text(-0.0), "-0.0");
  EXPECT_EQ(float64_text(1e20), "100000000000000000000.0");
  EXPECT_EQ(float64_text(1e21), "1e+21");
  EXPECT_EQ(float64_text(1e-5), "1.0000000000000000818e-05");
  EXPECT_EQ(float64_text(5e-324), "4.94065645841246544177e-324");
  EXPECT_EQ(float64_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(float64_text(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(float64_text(std::numeric_limits<double>::quiet_NaN()), "nan");
  // glibc prints a negative NaN as "-nan", which is not one of the three words.
  EXPECT_EQ(float64_text(-std::numeric_limits<double>::quiet_NaN()), "-nan.0");
  EXPECT_EQ(parse3("1e5").toString(), "100000.0");
}

// StoreFloat32::toString uses the same to_string: the float is widened to double and printed
// with DECIMAL_DIG digits too, not FLT_DECIMAL_DIG.
TEST(BottleTextYarp3, Float32Printing) {
  EXPECT_EQ(float32_text(0.1f), "0.100000001490116119385");
  EXPECT_EQ(float32_text(1.5f), "1.5");
  EXPECT_EQ(float32_text(3.0f), "3.0");
  EXPECT_EQ(float32_text(1e10f), "10000000000.0");
  EXPECT_EQ(float32_text(std::numeric_limits<float>::max()), "3.40282346638528859812e+38");
  EXPECT_EQ(float32_text(std::numeric_limits<float>::denorm_min()), "1.40129846432481707092e-45");
  EXPECT_EQ(float32_text(-std::numeric_limits<float>::infinity()), "-inf");
  EXPECT_EQ(float32_text(std::numeric_limits<float>::quiet_NaN()), "nan");
}

// The 4.x dialect keeps vtloc's strict parser (these are the 3.x quirks above, not in 4.x).
TEST(BottleTextYarp3, Yarp4DialectUnchanged) {
  EXPECT_EQ(Bottle::fromString("010", Dialect::yarp4).get(0).asInt32(), 10);
  EXPECT_EQ(Bottle::fromString("a(b)", Dialect::yarp4).size(), 2u);
  EXPECT_THROW(Bottle::fromString("{1 2 256}", Dialect::yarp4), ParseError);
}
