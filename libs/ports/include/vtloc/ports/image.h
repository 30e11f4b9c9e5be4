#pragma once
// yarp::sig::Image on the wire, as YARP 3.12.3 and 4.0.0 write and read it (sig/Image.cpp,
// sig/ImageNetworkHeader.h). The message is a Bottle-shaped 60-byte header, then the pixels:
//   int32 256 (LIST), int32 4, int32 9 (VOCAB32), 'mat', int32 9, int32 pixel code,
//   int32 257 (LIST|INT32), int32 5, int32 depth (bytes per pixel), int32 image size,
//   3.x: int16 quantum, int16 topIsLow (always 1) | 4.x: int32 quantum,
//   int32 width, int32 height, int32 12 (BLOB), int32 image size,
// and then `height` rows, top row first, each width*depth bytes padded with zeros to a multiple
// of the quantum (image size = height * padded row). Multi-byte samples are little-endian.
// The writer follows the dialect in the quantum field (a 4.x reader takes 3.x's 8 | 1 << 16 as
// quantum 65544 and its size check fails); the reader takes either form in both dialects.
//
// In memory there is no padding: rows are tightly packed. ImageOf<PixelRgb>, ImageOf<PixelMono>
// and ImageOf<PixelFloat> (depth in metres) are YARP's typed images; their reader converts the
// pixel codes where the conversion means something and refuses the rest (ParseError). `Image`
// holds any pixel code listed below as it came (YARP's FlexImage).
//
// A text connection carries the header and pixels as that Bottle's text, "[mat] [rgb] (3 32
// 65544 5 2) {...}" (4.x: "(3 32 8 5 2)"), both ways, as YARP's convertTextMode() does; it
// reads back as the image.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "vtloc/ports/bottle.h"

namespace vtloc::ports {

constexpr std::int32_t pixel_vocab(char a, char b, char c, char d = '\0') {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<unsigned char>(a)) |
                                   static_cast<std::uint32_t>(static_cast<unsigned char>(b)) << 8 |
                                   static_cast<std::uint32_t>(static_cast<unsigned char>(c)) << 16 |
                                   static_cast<std::uint32_t>(static_cast<unsigned char>(d)) << 24);
}

// YARP's pixel codes (yarp/sig/Image.h, YarpVocabPixelTypesEnum), named as YARP names them.
// Listed: the codes whose YARP pixel size and row layout agree, so they can be carried.
// YARP's HSV_FLOAT, RGB_SIGNED and YUV_422 are left out: YARP itself cannot allocate the first
// two, and the last one's declared depth (1) disagrees with its 2-byte rows.
enum PixelCode : std::int32_t {
  VOCAB_PIXEL_INVALID = 0,
  VOCAB_PIXEL_MONO = pixel_vocab('m', 'o', 'n', 'o'),
  VOCAB_PIXEL_MONO16 = pixel_vocab('m', 'o', '1', '6'),
  VOCAB_PIXEL_RGB = pixel_vocab('r', 'g', 'b'),
  VOCAB_PIXEL_RGBA = pixel_vocab('r', 'g', 'b', 'a'),
  VOCAB_PIXEL_BGRA = pixel_vocab('b', 'g', 'r', 'a'),
  VOCAB_PIXEL_INT = pixel_vocab('i', 'n', 't'),
  VOCAB_PIXEL_HSV = pixel_vocab('h', 's', 'v'),
  VOCAB_PIXEL_BGR = pixel_vocab('b', 'g', 'r'),
  VOCAB_PIXEL_MONO_SIGNED = pixel_vocab('s', 'i', 'g', 'n'),
  VOCAB_PIXEL_RGB_INT = pixel_vocab('r', 'g', 'b', 'i'),
  VOCAB_PIXEL_MONO_FLOAT = pixel_vocab('d', 'e', 'c'),
  VOCAB_PIXEL_RGB_FLOAT = pixel_vocab('r', 'g', 'b', '.'),
  VOCAB_PIXEL_ENCODING_BAYER_GRBG8 = pixel_vocab('g', 'r', 'b', 'g'),
  VOCAB_PIXEL_ENCODING_BAYER_GRBG16 = pixel_vocab('g', 'r', '1', '6'),
  VOCAB_PIXEL_ENCODING_BAYER_BGGR8 = pixel_vocab('b', 'g', 'g', 'r'),
  VOCAB_PIXEL_ENCODING_BAYER_BGGR16 = pixel_vocab('b', 'g', '1', '6'),
  VOCAB_PIXEL_ENCODING_BAYER_GBRG8 = pixel_vocab('g', 'b', 'r', 'g'),
  VOCAB_PIXEL_ENCODING_BAYER_GBRG16 = pixel_vocab('g', 'b', '1', '6'),
  VOCAB_PIXEL_ENCODING_BAYER_RGGB8 = pixel_vocab('r', 'g', 'g', 'b'),
  VOCAB_PIXEL_ENCODING_BAYER_RGGB16 = pixel_vocab('r', 'g', '1', '6'),
  VOCAB_PIXEL_YUV_420 = pixel_vocab('y', 'u', 'v', 'a'),
  VOCAB_PIXEL_YUV_444 = pixel_vocab('y', 'u', 'v', 'b'),
  VOCAB_PIXEL_YUV_411 = pixel_vocab('y', 'u', 'v', 'd'),
};

// Bytes per pixel of a listed code (YARP's pixelCode2Size); 0 for any other code.
std::size_t pixel_size(std::int32_t code);
// The code as YARP prints it ("rgb", "mo16"), or its number when it is not printable.
std::string pixel_code_name(std::int32_t code);

// The row alignment of every image YARP allocates (YARP_IMAGE_ALIGN): what write_wire uses.
inline constexpr std::int32_t kYarpImageQuantum = 8;
inline constexpr std::size_t kImageHeaderBytes = 60;

struct PixelRgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const PixelRgb&, const PixelRgb&) = default;
};
using PixelMono = std::uint8_t;
using PixelFloat = float;  // depth images: metres (YARP's VOCAB_PIXEL_MONO_FLOAT)
static_assert(sizeof(PixelRgb) == 3 && sizeof(PixelFloat) == 4);

template <typename P>
inline constexpr PixelCode pixel_code_of = VOCAB_PIXEL_INVALID;
template <>
inline constexpr PixelCode pixel_code_of<PixelRgb> = VOCAB_PIXEL_RGB;
template <>
inline constexpr PixelCode pixel_code_of<PixelMono> = VOCAB_PIXEL_MONO;
template <>
inline constexpr PixelCode pixel_code_of<PixelFloat> = VOCAB_PIXEL_MONO_FLOAT;

// An image of one pixel type: width*height pixels, row-major, top row first, no padding.
template <typename P>
struct ImageOf {
  static_assert(pixel_code_of<P> != VOCAB_PIXEL_INVALID,
                "ImageOf: PixelRgb, PixelMono or PixelFloat");
  static constexpr PixelCode pixel_code = pixel_code_of<P>;

  std::int32_t width = 0;
  std::int32_t height = 0;
  std::vector<P> pixels;

  ImageOf() = default;
  ImageOf(std::int32_t w, std::int32_t h, P fill = P{}) { resize(w, h, fill); }
  // Throws std::invalid_argument for a negative size.
  void resize(std::int32_t w, std::int32_t h, P fill = P{}) {
    if (w < 0 || h < 0) throw std::invalid_argument("image: negative size");
    width = w;
    height = h;
    pixels.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill);
  }
  P& operator()(std::int32_t x, std::int32_t y) { return pixels[index(x, y)]; }
  const P& operator()(std::int32_t x, std::int32_t y) const { return pixels[index(x, y)]; }
  friend bool operator==(const ImageOf&, const ImageOf&) = default;

 private:
  std::size_t index(std::int32_t x, std::int32_t y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
};
using ImageRgb = ImageOf<PixelRgb>;
using ImageMono = ImageOf<PixelMono>;
using ImageFloat = ImageOf<PixelFloat>;  // metres

// An image of any listed pixel code, its bytes as they travel (samples little-endian), rows
// tightly packed: height * width * pixel_size(pixel_code) bytes.
struct Image {
  std::int32_t pixel_code = VOCAB_PIXEL_INVALID;
  std::int32_t width = 0;
  std::int32_t height = 0;
  std::vector<std::uint8_t> bytes;
  std::size_t row_bytes() const { return static_cast<std::size_t>(width) * pixel_size(pixel_code); }
  friend bool operator==(const Image&, const Image&) = default;
};

// Where a validated message's rows are: `pixels` holds height rows of `row_stride` bytes, the
// first `row_bytes` of each being the pixels.
struct ImageWire {
  std::int32_t pixel_code = VOCAB_PIXEL_INVALID;
  std::int32_t width = 0;
  std::int32_t height = 0;
  std::int32_t quantum = 0;
  std::size_t row_bytes = 0;
  std::size_t row_stride = 0;
  std::string_view pixels;
};

// Validates one image message (all of `bytes`) and finds its rows. Throws ParseError on a
// message over limits.max_bytes, a truncated or inconsistent header (constant fields, an
// unlisted pixel code, depth vs code, negative sizes, quantum < 1, a quantum field whose high
// half is neither 0 (4.x, and 3.4 and older) nor 1 (3.x's topIsLow), or image size vs width,
// height, depth and quantum), or pixel bytes missing or left over. A message whose width or
// height is 0 is an empty image: YARP's reader takes it without looking at code or quantum.
ImageWire parse_image_wire(std::string_view bytes, const BottleLimits& limits);

// The message for `image` with rows padded to `quantum` (1..32767). Throws
// std::invalid_argument for an unlisted pixel code, a negative size, a byte count that is not
// width*height*pixel size, or a quantum out of range.
void write_image(const Image& image, std::string& out, Dialect d,
                 std::int32_t quantum = kYarpImageQuantum);
template <typename P>
void write_image(const ImageOf<P>& image, std::string& out, Dialect d,
                 std::int32_t quantum = kYarpImageQuantum);

// Port payloads (portable.h), rows padded to kYarpImageQuantum.
void write_wire(const Image& image, std::string& out, Dialect d);
// Takes the message's pixel code as it is (any listed code).
void read_wire(Image& image, std::string_view bytes, Dialect d, const BottleLimits& limits);
template <typename P>
void write_wire(const ImageOf<P>& image, std::string& out, Dialect d) {
  write_image(image, out, d);
}
// Converts to P where meaningful (throws ParseError otherwise; see image_reading_from):
//  PixelRgb:   rgb; bgr (channels swapped); rgba, bgra (alpha dropped); mono (grey r = g = b).
//  PixelMono:  mono; rgb, bgr, rgba, bgra as (r + g + b) / 3 rounded down, YARP's own rule.
//  PixelFloat: dec (32-bit float) only: mono16 or mono8 counts have no unit to become metres.
// Refused: every other code (mono16, hsv, signed, int, float RGB, Bayer, YUV, ...) and float
// images into 8-bit ones. The converted image may not exceed limits.max_bytes either.
template <typename P>
void read_wire(ImageOf<P>& image, std::string_view bytes, Dialect d, const BottleLimits& limits);

// Why a message with pixel code `from` cannot be read as `to` ("" when it can).
std::string image_reading_from(std::int32_t from, PixelCode to);

namespace detail {
// The message for `byte_count` bytes of packed rows; samples of `sample_bytes` bytes are in
// native order (1: bytes as they are).
void write_image_rows(std::int32_t code, std::int32_t width, std::int32_t height,
                      const void* pixels, std::size_t byte_count, std::size_t sample_bytes,
                      std::string& out, Dialect d, std::int32_t quantum);
// Throws ParseError unless `wire` converts to `to` within limits (checked before allocating).
void check_conversion(const ImageWire& wire, PixelCode to, const BottleLimits& limits);
// Writes the converted pixels, native byte order, to `out`: wire.width*wire.height pixels of
// `to`. Only after check_conversion accepted the pair.
void convert_pixels(const ImageWire& wire, PixelCode to, void* out);
}  // namespace detail

template <typename P>
void write_image(const ImageOf<P>& image, std::string& out, Dialect d, std::int32_t quantum) {
  detail::write_image_rows(ImageOf<P>::pixel_code, image.width, image.height, image.pixels.data(),
                           image.pixels.size() * sizeof(P),
                           std::is_same_v<P, PixelFloat> ? sizeof(float) : 1, out, d, quantum);
}

template <typename P>
void read_wire(ImageOf<P>& image, std::string_view bytes, Dialect, const BottleLimits& limits) {
  const ImageWire wire = parse_image_wire(bytes, limits);
  detail::check_conversion(wire, ImageOf<P>::pixel_code, limits);
  std::vector<P> pixels(static_cast<std::size_t>(wire.width) *
                        static_cast<std::size_t>(wire.height));
  if (!pixels.empty()) detail::convert_pixels(wire, ImageOf<P>::pixel_code, pixels.data());
  image.width = wire.width;
  image.height = wire.height;
  image.pixels = std::move(pixels);
}

}  // namespace vtloc::ports
