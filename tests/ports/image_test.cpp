// yarp::sig::Image on the wire (image.h): the header captured from YARP 3.12.3, golden mono and
// float messages derived from YARP's source, padding, every conversion and every refusal, text
// form, and images through ports over loopback.
#include "vtloc/ports/image.h"

#include <gtest/gtest.h>

#include <climits>
#include <cstring>
#include <optional>
#include <thread>

#include "hex.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/byte_order.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/port.h"
#include "vtloc/ports/portable.h"

using namespace vtloc::ports;
using namespace std::chrono_literals;
using vtloc::ports::test::hex;
using vtloc::ports::test::to_hex;

static_assert(Portable<Image> && Portable<ImageRgb> && Portable<ImageMono> && Portable<ImageFloat>);

namespace {

template <typename T>
std::string wire(const T& image) {
  std::string out;
  write_wire(image, out, Dialect::yarp3);
  return out;
}

template <typename T>
T read_as(std::string_view bytes, const BottleLimits& limits = {}) {
  T image;
  read_wire(image, bytes, Dialect::yarp3, limits);
  return image;
}

// 5 x 2 RGB, channel k of pixel (x, y) = 1 + 15y + 3x + k: bytes 01..0F, then 10..1E.
ImageRgb rgb_5x2() {
  ImageRgb im(5, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 5; ++x) {
      const auto v = static_cast<std::uint8_t>(1 + 15 * y + 3 * x);
      im(x, y) = {v, static_cast<std::uint8_t>(v + 1), static_cast<std::uint8_t>(v + 2)};
    }
  return im;
}

// A generic image of `code` from bytes given row by row (no padding).
Image flex(std::int32_t code, std::int32_t w, std::int32_t h, std::vector<std::uint8_t> bytes) {
  Image im;
  im.pixel_code = code;
  im.width = w;
  im.height = h;
  im.bytes = std::move(bytes);
  return im;
}

std::string wire_of(const Image& im, std::int32_t quantum = kYarpImageQuantum) {
  std::string out;
  write_image(im, out, Dialect::yarp3, quantum);
  return out;
}

void set_i32(std::string& bytes, std::size_t at, std::int32_t v) {
  std::string le;
  put_i32(le, v);
  bytes.replace(at, 4, le);
}
void set_i16(std::string& bytes, std::size_t at, std::int16_t v) {
  std::string le;
  put_le(le, v);
  bytes.replace(at, 2, le);
}

// The refusal names what was wrong.
template <typename T>
void expect_refused(const std::string& bytes, const std::string& says,
                    const BottleLimits& limits = {}) {
  try {
    (void)read_as<T>(bytes, limits);
    ADD_FAILURE() << "accepted; expected a refusal saying '" << says << "'";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

const std::string kRgbHeader5x2 =
    "00 01 00 00 04 00 00 00 09 00 00 00 6D 61 74 00 09 00 00 00 72 67 62 00 01 01 00 00 "
    "05 00 00 00 03 00 00 00 20 00 00 00 08 00 01 00 05 00 00 00 02 00 00 00 0C 00 00 00 "
    "20 00 00 00";

}  // namespace

TEST(Image, RgbGoldenAsCapturedFromYarp3) {
  // Header: captured from YARP 3.12.3 writing a 5 x 2 ImageOf<PixelRgb>. Rows: 15 pixel bytes
  // and 1 byte of padding each (quantum 8).
  const std::string golden = hex(kRgbHeader5x2 +
                                 " 01 02 03 04 05 06 07 08 09 0A 0B 0C 0D 0E 0F 00"
                                 " 10 11 12 13 14 15 16 17 18 19 1A 1B 1C 1D 1E 00");
  EXPECT_EQ(to_hex(wire(rgb_5x2())), to_hex(golden));
  EXPECT_EQ(read_as<ImageRgb>(golden), rgb_5x2());
}

TEST(Image, QuantumFieldPerDialect) {
  // YARP 4.0.0's ImageNetworkHeader has one NetInt32 quantum where 3.12.3 has NetInt16 quantum
  // and NetInt16 topIsLow (= 1): bytes 40..43 are 08 00 00 00 instead of 08 00 01 00.
  std::string v4_golden = wire(rgb_5x2());
  v4_golden[42] = 0;
  std::string v4;
  write_wire(rgb_5x2(), v4, Dialect::yarp4);
  EXPECT_EQ(to_hex(v4), to_hex(v4_golden));
  // Either form reads in either dialect.
  for (Dialect d : {Dialect::yarp3, Dialect::yarp4}) {
    for (const std::string& bytes : {v4, wire(rgb_5x2())}) {
      ImageRgb im;
      read_wire(im, bytes, d, {});
      EXPECT_EQ(im, rgb_5x2());
    }
  }
  // A high half other than 0 or 1 (for 4.x a quantum over 65535, which no writer uses, and for
  // 3.x a topIsLow that is not a bool) is refused.
  std::string odd = v4;
  odd[42] = 2;
  expect_refused<ImageRgb>(odd, "high half (3.x: topIsLow) is 2");
}

TEST(Image, MonoGoldenFromYarpSource) {
  ImageMono im(5, 2);
  for (int i = 0; i < 10; ++i)
    im.pixels[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(0xA0 + i);
  // Each field as sig/ImageNetworkHeader.h setFromImage() fills it for a resized
  // ImageOf<PixelMono>:
  const std::string golden =
      hex("00 01 00 00"   // listTag: BOTTLE_TAG_LIST
          " 04 00 00 00"  // listLen 4
          " 09 00 00 00"  // paramNameTag: BOTTLE_TAG_VOCAB32
          " 6D 61 74 00"  // paramName: createVocab32('m','a','t')
          " 09 00 00 00"  // paramIdTag: BOTTLE_TAG_VOCAB32
          " 6D 6F 6E 6F"  // id: VOCAB_PIXEL_MONO = 'mono'
          " 01 01 00 00"  // paramListTag: BOTTLE_TAG_LIST + BOTTLE_TAG_INT32
          " 05 00 00 00"  // paramListLen 5 (quantum and topIsLow share one int32)
          " 01 00 00 00"  // depth: getPixelSize(), sizeof(PixelMono) = 1
          " 10 00 00 00"  // imgSize: widthStep 8 (5 + PAD_BYTES(5, 8) = 3) * height 2 = 16
          " 08 00"        // quantum: YARP_IMAGE_ALIGN (8), what resize() allocates with
          " 01 00"        // topIsLow: setFromImage() always writes 1
          " 05 00 00 00"  // width
          " 02 00 00 00"  // height
          " 0C 00 00 00"  // paramBlobTag: BOTTLE_TAG_BLOB
          " 10 00 00 00"  // paramBlobLen = imgSize
          " A0 A1 A2 A3 A4 00 00 00"    // row 0 and its 3 padding bytes
          " A5 A6 A7 A8 A9 00 00 00");  // row 1
  EXPECT_EQ(to_hex(wire(im)), to_hex(golden));
  EXPECT_EQ(read_as<ImageMono>(golden), im);
}

TEST(Image, FloatGoldenFromYarpSource) {
  ImageFloat im(3, 2);
  im.pixels = {0.5f, 1.0f, 1.5f, 2.0f, 0.25f, 4.0f};
  const std::string golden =
      hex("00 01 00 00 04 00 00 00 09 00 00 00 6D 61 74 00 09 00 00 00"
          " 64 65 63 00"  // id: VOCAB_PIXEL_MONO_FLOAT = createVocab32('d','e','c')
          " 01 01 00 00 05 00 00 00"
          " 04 00 00 00"              // depth: sizeof(PixelFloat) = 4
          " 20 00 00 00"              // imgSize: widthStep 16 (12 + PAD_BYTES(12, 8) = 4) * 2 = 32
          " 08 00 01 00"              // quantum 8, topIsLow 1
          " 03 00 00 00 02 00 00 00"  // width 3, height 2
          " 0C 00 00 00 20 00 00 00"  // blob of imgSize bytes
          // IEEE-754 little-endian: 0.5, 1.0, 1.5, 4 bytes of padding; 2.0, 0.25, 4.0, padding.
          " 00 00 00 3F 00 00 80 3F 00 00 C0 3F 00 00 00 00"
          " 00 00 00 40 00 00 80 3E 00 00 80 40 00 00 00 00");
  EXPECT_EQ(to_hex(wire(im)), to_hex(golden));
  EXPECT_EQ(read_as<ImageFloat>(golden), im);
}

TEST(Image, PixelCodesAndNames) {
  EXPECT_EQ(VOCAB_PIXEL_RGB, 0x626772);
  EXPECT_EQ(VOCAB_PIXEL_MONO_FLOAT, 0x636564);
  EXPECT_EQ(pixel_code_name(VOCAB_PIXEL_MONO16), "mo16");
  EXPECT_EQ(pixel_code_name(VOCAB_PIXEL_RGB), "rgb");
  EXPECT_EQ(pixel_code_name(7), "7");
  EXPECT_EQ(pixel_size(VOCAB_PIXEL_RGB), 3u);
  EXPECT_EQ(pixel_size(VOCAB_PIXEL_BGRA), 4u);
  EXPECT_EQ(pixel_size(VOCAB_PIXEL_MONO16), 2u);
  EXPECT_EQ(pixel_size(VOCAB_PIXEL_RGB_FLOAT), 12u);
  EXPECT_EQ(pixel_size(pixel_vocab('h', 's', 'v', '.')), 0u);  // YARP cannot allocate it
  EXPECT_EQ(pixel_size(pixel_vocab('y', 'u', 'v', 'c')), 0u);  // depth 1, 2-byte rows
}

TEST(Image, PaddingFollowsTheQuantum) {
  // 3 x 2 RGB: rows of 9 bytes. Stride = 9 rounded up to the quantum (YARP's PAD_BYTES works for
  // any quantum, not only powers of two).
  const Image im =
      flex(VOCAB_PIXEL_RGB, 3, 2, {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14, 15, 16, 17, 18, 19});
  const struct {
    std::int32_t quantum;
    std::size_t stride;
  } cases[] = {{1, 9}, {3, 9}, {4, 12}, {5, 10}, {8, 16}, {16, 16}, {32, 32}};
  for (const auto& c : cases) {
    SCOPED_TRACE("quantum " + std::to_string(c.quantum));
    const std::string bytes = wire_of(im, c.quantum);
    ASSERT_EQ(bytes.size(), kImageHeaderBytes + 2 * c.stride);
    EXPECT_EQ(get_le<std::int16_t>(bytes.data() + 40), c.quantum);
    EXPECT_EQ(get_i32(bytes.data() + 36), static_cast<std::int32_t>(2 * c.stride));
    EXPECT_EQ(get_i32(bytes.data() + 56), static_cast<std::int32_t>(2 * c.stride));
    for (std::size_t row = 0; row < 2; ++row) {
      const std::string_view r(bytes.data() + kImageHeaderBytes + row * c.stride, c.stride);
      EXPECT_EQ(r.substr(0, 9),
                std::string_view(reinterpret_cast<const char*>(im.bytes.data()) + row * 9, 9));
      EXPECT_EQ(r.substr(9), std::string(c.stride - 9, '\0'));
    }
    // Any quantum reads back to the same packed pixels, generic and typed.
    EXPECT_EQ(read_as<Image>(bytes), im);
    const ImageRgb typed = read_as<ImageRgb>(bytes);
    EXPECT_EQ(typed(2, 1), (PixelRgb{17, 18, 19}));
    EXPECT_EQ(typed(0, 1), (PixelRgb{11, 12, 13}));
  }
}

TEST(Image, RoundTrips) {
  EXPECT_EQ(read_as<ImageRgb>(wire(rgb_5x2())), rgb_5x2());
  ImageFloat depth(4, 3, 0.0f);
  for (std::size_t i = 0; i < depth.pixels.size(); ++i)
    depth.pixels[i] = 0.001f * static_cast<float>(i * i) - 0.5f;
  depth(3, 2) = std::numeric_limits<float>::infinity();
  EXPECT_EQ(read_as<ImageFloat>(wire(depth)), depth);
  ImageMono mono(7, 1, 200);
  EXPECT_EQ(read_as<ImageMono>(wire(mono)), mono);
  // Codes no typed reader takes survive as a generic Image.
  const Image m16 = flex(VOCAB_PIXEL_MONO16, 3, 1, {0x34, 0x12, 0xFF, 0xFF, 0, 1});
  EXPECT_EQ(read_as<Image>(wire(m16)), m16);
  EXPECT_EQ(wire(m16).size(), kImageHeaderBytes + 8);
  const Image rgbf = flex(VOCAB_PIXEL_RGB_FLOAT, 1, 1, std::vector<std::uint8_t>(12, 7));
  EXPECT_EQ(read_as<Image>(wire(rgbf)), rgbf);
  // The generic and the typed writer agree.
  const ImageRgb im = rgb_5x2();
  std::vector<std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(im.pixels.data()),
                                  reinterpret_cast<const std::uint8_t*>(im.pixels.data()) + 30);
  EXPECT_EQ(wire(flex(VOCAB_PIXEL_RGB, 5, 2, bytes)), wire(im));
}

TEST(Image, EmptyImages) {
  // Ours: the header alone, depth of the type, size 0.
  const std::string bytes = wire(ImageRgb{});
  ASSERT_EQ(bytes.size(), kImageHeaderBytes);
  EXPECT_EQ(get_i32(bytes.data() + 32), 3);
  EXPECT_EQ(get_i32(bytes.data() + 36), 0);
  EXPECT_EQ(read_as<ImageRgb>(bytes), ImageRgb{});
  // YARP's never-resized ImageOf goes out with quantum 0; its empty FlexImage with pixel code 0
  // and depth 0. YARP's reader takes both (it stops at the header when width or height is 0).
  std::string yarp_empty = bytes;
  set_i16(yarp_empty, 40, 0);
  EXPECT_EQ(read_as<ImageRgb>(yarp_empty), ImageRgb{});
  std::string flex_empty = yarp_empty;
  set_i32(flex_empty, 20, 0);
  set_i32(flex_empty, 32, 0);
  EXPECT_EQ(read_as<ImageMono>(flex_empty), ImageMono{});
  EXPECT_EQ(read_as<Image>(flex_empty), Image{});
  EXPECT_EQ(wire(Image{}), flex_empty.substr(0, 40) + bytes.substr(40));  // ours: quantum 8
  // 0 x 3 keeps its height.
  const ImageMono tall = read_as<ImageMono>(wire(ImageMono(0, 3)));
  EXPECT_EQ(tall.width, 0);
  EXPECT_EQ(tall.height, 3);
  EXPECT_TRUE(tall.pixels.empty());
  // 0 x INT32_MAX takes no time either way (fuzz_image found the writer visiting each empty
  // row: 12 s in Release; now microseconds, so a bound of 1 s cannot fail on a loaded machine).
  const auto start = std::chrono::steady_clock::now();
  const ImageMono no_columns = read_as<ImageMono>(wire(ImageMono(0, INT32_MAX)));
  EXPECT_EQ(no_columns.height, INT32_MAX);
  EXPECT_EQ(wire(no_columns).size(), kImageHeaderBytes);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 1s);
  // ... but an empty image with pixel bytes is inconsistent.
  std::string with_bytes = bytes + std::string(8, '\0');
  set_i32(with_bytes, 36, 8);
  set_i32(with_bytes, 56, 8);
  expect_refused<ImageRgb>(with_bytes, "for an empty image");
}

TEST(Image, RgbReaderConvertsColourAndGrey) {
  // Two pixels per source; the expected RGB is written out by hand from the layouts.
  const ImageRgb want = [&] {
    ImageRgb im(2, 1);
    im(0, 0) = {10, 20, 30};
    im(1, 0) = {200, 100, 0};
    return im;
  }();
  // bgr: b, g, r in memory.
  EXPECT_EQ(read_as<ImageRgb>(wire(flex(VOCAB_PIXEL_BGR, 2, 1, {30, 20, 10, 0, 100, 200}))), want);
  // rgba: r, g, b, a; alpha dropped.
  EXPECT_EQ(
      read_as<ImageRgb>(wire(flex(VOCAB_PIXEL_RGBA, 2, 1, {10, 20, 30, 255, 200, 100, 0, 7}))),
      want);
  // bgra: b, g, r, a (YARP's PixelBgra).
  EXPECT_EQ(read_as<ImageRgb>(wire(flex(VOCAB_PIXEL_BGRA, 2, 1, {30, 20, 10, 1, 0, 100, 200, 2}))),
            want);
  // mono: grey, r = g = b = v.
  ImageRgb grey(3, 1);
  grey(0, 0) = {0, 0, 0};
  grey(1, 0) = {128, 128, 128};
  grey(2, 0) = {255, 255, 255};
  EXPECT_EQ(read_as<ImageRgb>(wire(flex(VOCAB_PIXEL_MONO, 3, 1, {0, 128, 255}))), grey);
  // With padding on two rows (bgra 3 x 2, quantum 8: 12 bytes + 4 per row).
  const Image bgra = flex(VOCAB_PIXEL_BGRA, 3, 2, {1,  2,  3,  0, 4,  5,  6,  0, 7,  8,  9,  0,
                                                   11, 12, 13, 0, 14, 15, 16, 0, 17, 18, 19, 0});
  const ImageRgb got = read_as<ImageRgb>(wire(bgra));
  EXPECT_EQ(got(0, 0), (PixelRgb{3, 2, 1}));
  EXPECT_EQ(got(2, 0), (PixelRgb{9, 8, 7}));
  EXPECT_EQ(got(0, 1), (PixelRgb{13, 12, 11}));
  EXPECT_EQ(got(2, 1), (PixelRgb{19, 18, 17}));
}

TEST(Image, MonoReaderAveragesColourAsYarp) {
  // YARP's CopyPixel(PixelRgb -> PixelMono): (r + g + b) / 3 in integers, rounded down.
  // Pixels: (1, 1, 2) -> 4/3 = 1; (255, 255, 254) -> 764/3 = 254; (0, 0, 255) -> 85;
  // (255, 255, 255) -> 255.
  const std::vector<std::uint8_t> want = {1, 254, 85, 255};
  const auto expect_mono = [&](const Image& src) {
    SCOPED_TRACE(pixel_code_name(src.pixel_code));
    const ImageMono got = read_as<ImageMono>(wire(src));
    ASSERT_EQ(got.width, 4);
    ASSERT_EQ(got.height, 1);
    EXPECT_EQ(got.pixels, want);
  };
  expect_mono(flex(VOCAB_PIXEL_RGB, 4, 1, {1, 1, 2, 255, 255, 254, 0, 0, 255, 255, 255, 255}));
  expect_mono(flex(VOCAB_PIXEL_BGR, 4, 1, {2, 1, 1, 254, 255, 255, 255, 0, 0, 255, 255, 255}));
  expect_mono(
      flex(VOCAB_PIXEL_RGBA, 4, 1, {1, 1, 2, 9, 255, 255, 254, 9, 0, 0, 255, 9, 255, 255, 255, 9}));
  expect_mono(
      flex(VOCAB_PIXEL_BGRA, 4, 1, {2, 1, 1, 0, 254, 255, 255, 0, 255, 0, 0, 0, 255, 255, 255, 0}));
  // Mono of another quantum: the same bytes.
  const Image mono = flex(VOCAB_PIXEL_MONO, 3, 2, {1, 2, 3, 4, 5, 6});
  for (std::int32_t q : {1, 4, 8}) {
    const ImageMono got = read_as<ImageMono>(wire_of(mono, q));
    EXPECT_EQ(got.pixels, mono.bytes) << "quantum " << q;
  }
}

TEST(Image, RefusedConversions) {
  const auto refused = [](std::int32_t code, auto reader, const std::string& says) {
    SCOPED_TRACE(pixel_code_name(code));
    const std::size_t px = pixel_size(code);
    ASSERT_NE(px, 0u);
    const std::string bytes = wire(flex(code, 2, 1, std::vector<std::uint8_t>(2 * px, 1)));
    expect_refused<decltype(reader)>(bytes, says);
  };
  // RGB and mono readers: 16-bit, float and the other codes.
  refused(VOCAB_PIXEL_MONO16, ImageRgb{}, "only the low byte");
  refused(VOCAB_PIXEL_MONO16, ImageMono{}, "only the low byte");
  refused(VOCAB_PIXEL_MONO_FLOAT, ImageRgb{}, "metres are not intensities");
  refused(VOCAB_PIXEL_MONO_FLOAT, ImageMono{}, "metres are not intensities");
  for (std::int32_t code :
       {VOCAB_PIXEL_HSV, VOCAB_PIXEL_INT, VOCAB_PIXEL_MONO_SIGNED, VOCAB_PIXEL_RGB_INT,
        VOCAB_PIXEL_RGB_FLOAT, VOCAB_PIXEL_ENCODING_BAYER_GRBG8, VOCAB_PIXEL_ENCODING_BAYER_RGGB16,
        VOCAB_PIXEL_YUV_420}) {
    refused(code, ImageRgb{}, "cannot be read as rgb");
    refused(code, ImageMono{}, "cannot be read as mono");
    refused(code, ImageFloat{}, "cannot be read as dec");
  }
  // Float reader: only floats (an 8- or 16-bit count has no unit to become metres).
  refused(VOCAB_PIXEL_MONO16, ImageFloat{}, "counts have no unit");
  refused(VOCAB_PIXEL_MONO, ImageFloat{}, "counts have no unit");
  refused(VOCAB_PIXEL_RGB, ImageFloat{}, "readable: dec only");
  refused(VOCAB_PIXEL_BGRA, ImageFloat{}, "readable: dec only");
  // What is refused for one reader is read by the generic one.
  const Image m16 = flex(VOCAB_PIXEL_MONO16, 2, 1, {1, 2, 3, 4});
  EXPECT_EQ(read_as<Image>(wire(m16)), m16);
  EXPECT_EQ(image_reading_from(VOCAB_PIXEL_BGR, VOCAB_PIXEL_RGB), "");
  EXPECT_NE(image_reading_from(VOCAB_PIXEL_RGB, VOCAB_PIXEL_BGR), "");
}

TEST(Image, RefusedHeaders) {
  const std::string good = wire(rgb_5x2());
  ASSERT_NO_THROW(read_as<ImageRgb>(good));
  const auto with = [&](std::size_t at, std::int32_t v) {
    std::string b = good;
    set_i32(b, at, v);
    return b;
  };
  // Truncated header, truncated and excess pixels.
  expect_refused<ImageRgb>(good.substr(0, 59), "truncated header");
  expect_refused<ImageRgb>("", "truncated header");
  expect_refused<ImageRgb>(good.substr(0, good.size() - 1), "31 pixel bytes");
  expect_refused<ImageRgb>(good + "x", "33 pixel bytes");
  expect_refused<Image>(good.substr(0, 60), "0 pixel bytes");
  // Constant fields.
  expect_refused<ImageRgb>(with(0, 257), "list tag");
  expect_refused<ImageRgb>(with(4, 3), "list length");
  expect_refused<ImageRgb>(with(8, 4), "name tag");
  expect_refused<ImageRgb>(with(12, pixel_vocab('m', 'a', 'x')), "name ('mat')");
  expect_refused<ImageRgb>(with(16, 1), "pixel code tag");
  expect_refused<ImageRgb>(with(24, 256), "parameter list tag");
  expect_refused<ImageRgb>(with(28, 6), "parameter count");
  expect_refused<ImageRgb>(with(52, 4), "blob tag");
  // Pixel code and depth.
  expect_refused<ImageRgb>(with(20, pixel_vocab('x', 'y', 'z')), "pixel code xyz is not one");
  expect_refused<Image>(with(20, pixel_vocab('h', 's', 'v', '.')), "is not one images carry");
  expect_refused<ImageRgb>(with(32, 4), "depth 4 for pixel code rgb");
  expect_refused<ImageRgb>(with(32, -3), "depth -3");
  // Sizes: negative, blob length, image size vs rows.
  expect_refused<ImageRgb>(with(44, -5), "negative size");
  expect_refused<ImageRgb>(with(48, -2), "negative size");
  expect_refused<ImageRgb>(with(36, -32), "negative image size");
  expect_refused<ImageRgb>(with(56, 31), "blob of 31 bytes");
  {
    std::string b = with(44, 4);  // 4 x 2: rows of 12 padded to 16, still 32 bytes: accepted
    EXPECT_NO_THROW(read_as<ImageRgb>(b));
    b = with(44, 6);  // 6 x 2: rows of 18 padded to 24 = 48 bytes, not 32
    expect_refused<ImageRgb>(b, "image size 32 is not 2 rows of 6x3 bytes padded to 8");
    b = with(48, 1);  // one row of 16 bytes, not 32
    expect_refused<ImageRgb>(b, "is not 1 rows");
  }
  // Quantum: zero or negative on a non-empty image; topIsLow other than 0 or 1.
  {
    std::string b = good;
    set_i16(b, 40, 0);
    expect_refused<ImageRgb>(b, "quantum 0");
    set_i16(b, 40, -8);
    expect_refused<ImageRgb>(b, "quantum -8");
    b = good;
    set_i16(b, 40, 16);  // rows of 15 padded to 16 either way: the same bytes
    EXPECT_EQ(read_as<ImageRgb>(b), rgb_5x2());
    set_i16(b, 40, 1);  // tight rows would be 30 bytes
    expect_refused<ImageRgb>(b, "padded to 1");
    b = good;
    set_i16(b, 42, 0);  // YARP 3.4 and older
    EXPECT_EQ(read_as<ImageRgb>(b), rgb_5x2());
    set_i16(b, 42, 2);
    expect_refused<ImageRgb>(b, "topIsLow");
  }
}

TEST(Image, GiganticSizesAreRefusedBeforeAllocating) {
  const std::string good = wire(rgb_5x2());
  // Products that overflow 64 bits (rows of 2^31 * 12 bytes, 2^31 of them) or 32.
  std::string b = good;
  set_i32(b, 20, VOCAB_PIXEL_RGB_FLOAT);
  set_i32(b, 32, 12);
  set_i32(b, 44, INT32_MAX);
  set_i32(b, 48, INT32_MAX);
  expect_refused<Image>(b, "image size 32 is not");
  set_i32(b, 36, INT32_MAX);
  set_i32(b, 56, INT32_MAX);
  expect_refused<Image>(b, "pixel bytes for an image size of 2147483647");
  // 1431655765 x 2^30 rgb.: rows of 17179869180 bytes padded to 8 are 2^34 bytes, 2^30 rows
  // are 2^64 bytes, which wraps to the 0 bytes declared and sent: refused, not allocated.
  b = good.substr(0, kImageHeaderBytes);
  set_i32(b, 20, VOCAB_PIXEL_RGB_FLOAT);
  set_i32(b, 32, 12);
  set_i32(b, 36, 0);
  set_i32(b, 56, 0);
  set_i32(b, 44, 1431655765);
  set_i32(b, 48, 1 << 30);
  expect_refused<Image>(b, "image size 0 is not 1073741824 rows");
  // A header that declares more than arrived is refused on the byte count, without allocating.
  b = good;
  set_i32(b, 44, 1 << 16);  // 65536 x 1024 RGB: 192 MiB declared, consistent, 32 bytes sent
  set_i32(b, 48, 1 << 10);
  set_i32(b, 36, 3 << 26);
  set_i32(b, 56, 3 << 26);
  expect_refused<ImageRgb>(b, "32 pixel bytes for an image size of 201326592");
  // The message over the limit.
  BottleLimits small;
  small.max_bytes = good.size() - 1;
  expect_refused<ImageRgb>(good, "over the limit of", small);
  // The converted image over the limit: 10 mono bytes become 30 RGB bytes.
  const std::string mono = wire(flex(VOCAB_PIXEL_MONO, 5, 2, std::vector<std::uint8_t>(10, 3)));
  small.max_bytes = mono.size();  // 76: the message fits, 30 converted bytes fit
  EXPECT_NO_THROW(read_as<ImageRgb>(mono, small));
  const std::string big = wire(flex(VOCAB_PIXEL_MONO, 64, 2, std::vector<std::uint8_t>(128, 3)));
  small.max_bytes = big.size();  // 188 bytes: 128 mono fit, 384 RGB do not
  EXPECT_NO_THROW(read_as<ImageMono>(big, small));
  expect_refused<ImageRgb>(big, "64x2 as rgb is over the limit of 188", small);
}

TEST(Image, WriterRefusesInconsistentImages) {
  std::string out;
  const Dialect d = Dialect::yarp3;
  EXPECT_THROW(write_image(flex(VOCAB_PIXEL_RGB, 2, 2, {1, 2, 3}), out, d), std::invalid_argument);
  EXPECT_THROW(write_image(flex(pixel_vocab('h', 's', 'v', '.'), 1, 1, {1}), out, d),
               std::invalid_argument);
  EXPECT_THROW(write_image(flex(VOCAB_PIXEL_MONO, -1, 1, {}), out, d), std::invalid_argument);
  EXPECT_THROW(write_image(flex(VOCAB_PIXEL_MONO, 1, 1, {1}), out, d, 0), std::invalid_argument);
  EXPECT_THROW(write_image(flex(VOCAB_PIXEL_MONO, 1, 1, {1}), out, d, 32768),
               std::invalid_argument);
  ImageRgb bad(2, 2);
  bad.pixels.pop_back();
  EXPECT_THROW(write_image(bad, out, d), std::invalid_argument);
  EXPECT_THROW(ImageMono(-1, 2), std::invalid_argument);
  EXPECT_TRUE(out.empty());
}

TEST(Image, TextFormIsTheBottleYarpPrints) {
  // YARP's Image::write/read call convertTextMode(): on a text connection the header and pixels
  // travel as the Bottle they are. quantum 8 | topIsLow 1 << 16 = 65544.
  const std::string bytes = wire(rgb_5x2());
  const std::string text = Bottle::fromBinary(bytes, Dialect::yarp3).toString();
  EXPECT_EQ(text,
            "[mat] [rgb] (3 32 65544 5 2) {1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 0 16 17 18 19 20 "
            "21 22 23 24 25 26 27 28 29 30 0}");
  for (Dialect d : {Dialect::yarp3, Dialect::yarp4}) {
    EXPECT_EQ(to_hex(Bottle::fromString(text, d).toBinary(d)), to_hex(bytes));
  }
  // 4.x: the quantum field is the int32 8.
  std::string v4;
  write_wire(rgb_5x2(), v4, Dialect::yarp4);
  const std::string text4 = Bottle::fromBinary(v4, Dialect::yarp4).toString();
  EXPECT_EQ(text4.substr(0, 29), "[mat] [rgb] (3 32 8 5 2) {1 2");
  EXPECT_EQ(to_hex(Bottle::fromString(text4, Dialect::yarp4).toBinary(Dialect::yarp4)), to_hex(v4));
}

namespace {
PortOptions local() {
  PortOptions o;
  o.register_name = false;
  o.timeout = 5000ms;
  return o;
}

// Writes `image` from a Port to a strict BufferedPort<R> over `carrier`; what R read, if it
// arrived within 5 s (fast_tcp has no ack to wait for).
template <typename R, typename T>
std::optional<R> through_ports(const T& image, Carrier carrier) {
  BufferedPort<R> r;
  r.setStrict();
  r.open("/img:i", local());
  Port w;
  w.open("/img:o", local());
  if (!w.addOutput(r.core().contact(), carrier) || !w.write(image)) return std::nullopt;
  for (auto until = std::chrono::steady_clock::now() + 5s; std::chrono::steady_clock::now() < until;
       std::this_thread::sleep_for(1ms))
    if (R* got = r.read(false)) return *got;
  return std::nullopt;
}
}  // namespace

TEST(Image, ThroughBufferedPortsOverTcpAndFastTcp) {
  BufferedPort<ImageRgb> r;
  r.setStrict();
  r.open("/img:i", local());
  BufferedPort<ImageRgb> w;
  w.open("/img:o", local());
  ASSERT_TRUE(w.addOutput(r.core().contact()));
  ImageRgb& im = w.prepare();
  im.resize(320, 240);
  for (std::size_t i = 0; i < im.pixels.size(); ++i)
    im.pixels[i] = {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i >> 8),
                    static_cast<std::uint8_t>(i >> 16)};
  w.writeStrict();
  ImageRgb* got = r.read();
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(*got, im);

  // A depth image over fast_tcp, and a BGR one read by a mono reader.
  ImageFloat depth(64, 48, 1.25f);
  depth(63, 47) = 0.0f;
  EXPECT_EQ(through_ports<ImageFloat>(depth, Carrier::fast_tcp), depth);
  const auto mono =
      through_ports<ImageMono>(flex(VOCAB_PIXEL_BGR, 2, 1, {0, 0, 255, 30, 60, 90}), Carrier::tcp);
  ASSERT_TRUE(mono.has_value());
  EXPECT_EQ(mono->pixels, (std::vector<std::uint8_t>{85, 60}));
}

TEST(Image, ThroughATextCarrierAsYarpDoes) {
  // The writer sends the Bottle text, the reader parses it back into the binary image.
  EXPECT_EQ(through_ports<ImageRgb>(rgb_5x2(), Carrier::text_ack), rgb_5x2());
  EXPECT_EQ(through_ports<ImageFloat>(ImageFloat(2, 3, 0.75f), Carrier::text),
            ImageFloat(2, 3, 0.75f));
}

TEST(Image, APortReaderIgnoresARefusedImage) {
  Port r;
  r.open("/depth:i", local());
  Port w;
  w.open("/mono:o", local());
  ASSERT_TRUE(w.addOutput(r.core().contact()));
  std::thread writer([&] {
    EXPECT_TRUE(w.write(ImageMono(2, 2, 9)));  // not metres
    EXPECT_TRUE(w.write(ImageFloat(2, 2, 0.5f)));
  });
  ImageFloat got;
  EXPECT_FALSE(r.read(got));  // logged and ignored
  EXPECT_TRUE(got.pixels.empty());
  EXPECT_TRUE(r.read(got));
  EXPECT_EQ(got, ImageFloat(2, 2, 0.5f));
  writer.join();
}
