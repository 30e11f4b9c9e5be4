#include "vtloc/ports/image.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstring>
#include <limits>

#include "vtloc/ports/byte_order.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/value.h"

namespace vtloc::ports {

namespace {

// Offsets in the 60-byte header (sig/ImageNetworkHeader.h, fields in that order).
constexpr std::size_t kListTag = 0, kListLen = 4, kNameTag = 8, kName = 12, kIdTag = 16, kId = 20,
                      kParamTag = 24, kParamLen = 28, kDepth = 32, kSize = 36, kQuantum = 40,
                      kTopIsLow = 42, kWidth = 44, kHeight = 48, kBlobTag = 52, kBlobLen = 56;
constexpr std::int32_t kMat = pixel_vocab('m', 'a', 't');
constexpr std::int32_t kMaxQuantum = std::numeric_limits<std::int16_t>::max();

std::size_t padded(std::size_t row, std::size_t quantum) {
  const std::size_t rem = row % quantum;  // YARP's PAD_BYTES: any quantum, not only powers of 2
  return rem == 0 ? row : row + (quantum - rem);
}

// Where each channel of an 8-bit colour or grey pixel is, and how many bytes a pixel takes:
// the pixel codes an RGB or mono reader converts from.
struct Channels {
  std::int32_t code;
  std::size_t r, g, b, step;
};
constexpr Channels kChannels[] = {
    {VOCAB_PIXEL_RGB, 0, 1, 2, 3},  {VOCAB_PIXEL_BGR, 2, 1, 0, 3},  {VOCAB_PIXEL_RGBA, 0, 1, 2, 4},
    {VOCAB_PIXEL_BGRA, 2, 1, 0, 4}, {VOCAB_PIXEL_MONO, 0, 0, 0, 1},
};
const Channels* channels_of(std::int32_t code) {
  for (const Channels& c : kChannels)
    if (c.code == code) return &c;
  return nullptr;
}

std::string name(std::int32_t code) { return pixel_code_name(code); }

}  // namespace

std::size_t pixel_size(std::int32_t code) {
  switch (code) {
    case VOCAB_PIXEL_MONO:
    case VOCAB_PIXEL_MONO_SIGNED:
    case VOCAB_PIXEL_ENCODING_BAYER_GRBG8:
    case VOCAB_PIXEL_ENCODING_BAYER_BGGR8:
    case VOCAB_PIXEL_ENCODING_BAYER_GBRG8:
    case VOCAB_PIXEL_ENCODING_BAYER_RGGB8:
    case VOCAB_PIXEL_YUV_420:
    case VOCAB_PIXEL_YUV_444:
    case VOCAB_PIXEL_YUV_411:
      return 1;
    case VOCAB_PIXEL_MONO16:
    case VOCAB_PIXEL_ENCODING_BAYER_GRBG16:
    case VOCAB_PIXEL_ENCODING_BAYER_BGGR16:
    case VOCAB_PIXEL_ENCODING_BAYER_GBRG16:
    case VOCAB_PIXEL_ENCODING_BAYER_RGGB16:
      return 2;
    case VOCAB_PIXEL_RGB:
    case VOCAB_PIXEL_BGR:
    case VOCAB_PIXEL_HSV:
      return 3;
    case VOCAB_PIXEL_RGBA:
    case VOCAB_PIXEL_BGRA:
    case VOCAB_PIXEL_INT:
    case VOCAB_PIXEL_MONO_FLOAT:
      return 4;
    case VOCAB_PIXEL_RGB_INT:
    case VOCAB_PIXEL_RGB_FLOAT:
      return 12;
    default:
      return 0;
  }
}

std::string pixel_code_name(std::int32_t code) {
  const std::string word = decode_vocab(static_cast<std::uint32_t>(code));
  const bool printable = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isgraph(static_cast<unsigned char>(c)) != 0;
  });
  return printable ? word : std::to_string(code);
}

std::string image_reading_from(std::int32_t from, PixelCode to) {
  const std::string what = "image: a " + name(from) + " image cannot be read as " + name(to);
  switch (to) {
    case VOCAB_PIXEL_RGB:
    case VOCAB_PIXEL_MONO:
      if (channels_of(from) != nullptr) return "";
      if (from == VOCAB_PIXEL_MONO16)
        return what + ": YARP would keep only the low byte of each 16-bit sample";
      if (from == VOCAB_PIXEL_MONO_FLOAT) return what + ": metres are not intensities";
      return what + " (readable as " + name(to) + ": rgb, bgr, rgba, bgra, mono)";
    case VOCAB_PIXEL_MONO_FLOAT:
      if (from == VOCAB_PIXEL_MONO_FLOAT) return "";
      if (from == VOCAB_PIXEL_MONO16 || from == VOCAB_PIXEL_MONO)
        return what + " (depth in metres): its counts have no unit";
      return what + " (depth in metres; readable: dec only)";
    default:
      return "image: no reader converts to " + name(to);
  }
}

ImageWire parse_image_wire(std::string_view bytes, const BottleLimits& limits) {
  if (bytes.size() > limits.max_bytes)
    throw ParseError("image: " + std::to_string(bytes.size()) + " bytes, over the limit of " +
                         std::to_string(limits.max_bytes),
                     0);
  if (bytes.size() < kImageHeaderBytes)
    throw ParseError("image: truncated header (" + std::to_string(bytes.size()) + " of " +
                         std::to_string(kImageHeaderBytes) + " bytes)",
                     bytes.size());
  const char* p = bytes.data();
  const auto expect = [p](std::size_t at, std::int32_t want, const char* field) {
    const std::int32_t got = get_i32(p + at);
    if (got != want)
      throw ParseError("image: header " + std::string(field) + " is " + std::to_string(got) +
                           ", not " + std::to_string(want),
                       at);
  };
  expect(kListTag, tag::list, "list tag");
  expect(kListLen, 4, "list length");
  expect(kNameTag, tag::vocab32, "name tag");
  expect(kName, kMat, "name ('mat')");
  expect(kIdTag, tag::vocab32, "pixel code tag");
  expect(kParamTag, tag::list | tag::int32, "parameter list tag");
  expect(kParamLen, 5, "parameter count");
  expect(kBlobTag, tag::blob, "blob tag");

  ImageWire w;
  w.pixel_code = get_i32(p + kId);
  const std::int32_t depth = get_i32(p + kDepth);
  const std::int32_t size = get_i32(p + kSize);
  w.quantum = get_le<std::int16_t>(p + kQuantum);
  const std::int16_t top_is_low = get_le<std::int16_t>(p + kTopIsLow);
  w.width = get_i32(p + kWidth);
  w.height = get_i32(p + kHeight);
  const std::int32_t blob = get_i32(p + kBlobLen);
  if (w.width < 0 || w.height < 0)
    throw ParseError(
        "image: negative size " + std::to_string(w.width) + "x" + std::to_string(w.height), kWidth);
  if (size < 0) throw ParseError("image: negative image size " + std::to_string(size), kSize);
  if (blob != size)
    throw ParseError("image: blob of " + std::to_string(blob) + " bytes for an image size of " +
                         std::to_string(size),
                     kBlobLen);
  // YARP 3.5 to 3.12 write topIsLow 1 here; 4.x (and 3.4 and older) send the quantum as one
  // int32, so 0. Either dialect takes both.
  if (top_is_low != 0 && top_is_low != 1)
    throw ParseError("image: the quantum field's high half (3.x: topIsLow) is " +
                         std::to_string(top_is_low) + ", not 0 or 1",
                     kTopIsLow);
  const std::size_t have = bytes.size() - kImageHeaderBytes;
  if (have != static_cast<std::size_t>(size))
    throw ParseError("image: " + std::to_string(have) + " pixel bytes for an image size of " +
                         std::to_string(size),
                     kImageHeaderBytes);
  if (w.width == 0 || w.height == 0) {
    // YARP's reader stops at the header here (sig/Image.cpp, Image::read); an image never
    // allocated goes out with quantum 0 and a FlexImage with pixel code 0, depth 0.
    if (size != 0)
      throw ParseError("image: " + std::to_string(size) + " pixel bytes for an empty image", kSize);
    return w;
  }
  const std::size_t px = pixel_size(w.pixel_code);
  if (px == 0)
    throw ParseError("image: pixel code " + name(w.pixel_code) + " is not one images carry", kId);
  if (depth < 0 || static_cast<std::size_t>(depth) != px)
    throw ParseError("image: depth " + std::to_string(depth) + " for pixel code " +
                         name(w.pixel_code) + " (" + std::to_string(px) + " bytes per pixel)",
                     kDepth);
  if (w.quantum < 1)
    throw ParseError("image: quantum " + std::to_string(w.quantum) + " (rows need one >= 1)",
                     kQuantum);
  w.row_bytes = static_cast<std::size_t>(w.width) * px;
  w.row_stride = padded(w.row_bytes, static_cast<std::size_t>(w.quantum));
  const std::size_t rows = static_cast<std::size_t>(w.height);
  if (w.row_stride > std::numeric_limits<std::size_t>::max() / rows ||
      w.row_stride * rows != static_cast<std::size_t>(size))
    throw ParseError("image: image size " + std::to_string(size) + " is not " +
                         std::to_string(w.height) + " rows of " + std::to_string(w.width) + "x" +
                         std::to_string(depth) + " bytes padded to " + std::to_string(w.quantum),
                     kSize);
  w.pixels = bytes.substr(kImageHeaderBytes);
  return w;
}

namespace detail {

void write_image_rows(std::int32_t code, std::int32_t width, std::int32_t height,
                      const void* pixels, std::size_t byte_count, std::size_t sample_bytes,
                      std::string& out, Dialect d, std::int32_t quantum) {
  if (quantum < 1 || quantum > kMaxQuantum)
    throw std::invalid_argument("image: quantum " + std::to_string(quantum) + " not in 1..32767");
  if (width < 0 || height < 0) throw std::invalid_argument("image: negative size");
  const std::size_t px = pixel_size(code);
  const std::size_t row = static_cast<std::size_t>(width) * px;
  const std::size_t rows = static_cast<std::size_t>(height);
  if (px == 0 && !(code == VOCAB_PIXEL_INVALID && (width == 0 || height == 0)))
    throw std::invalid_argument("image: pixel code " + name(code) + " is not one images carry");
  if (byte_count != row * rows)
    throw std::invalid_argument("image: " + std::to_string(byte_count) + " bytes for " +
                                std::to_string(width) + "x" + std::to_string(height) + " " +
                                name(code) + " pixels");
  const std::size_t stride = padded(row, static_cast<std::size_t>(quantum));
  if (rows != 0 &&
      stride > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) / rows)
    throw std::invalid_argument("image: over the 2 GiB a YARP image can declare");
  const std::int32_t size = static_cast<std::int32_t>(stride * rows);

  const std::size_t start = out.size();
  out.reserve(start + kImageHeaderBytes + static_cast<std::size_t>(size));
  put_i32(out, tag::list);
  put_i32(out, 4);
  put_i32(out, tag::vocab32);
  put_i32(out, kMat);
  put_i32(out, tag::vocab32);
  put_i32(out, code);
  put_i32(out, tag::list | tag::int32);
  put_i32(out, 5);  // quantum and topIsLow share one int32
  put_i32(out, static_cast<std::int32_t>(px));
  put_i32(out, size);
  if (d == Dialect::yarp3) {
    put_le(out, static_cast<std::int16_t>(quantum));
    put_le(out, static_cast<std::int16_t>(1));  // topIsLow as YARP 3 writes it
  } else {
    put_i32(out, quantum);
  }
  put_i32(out, width);
  put_i32(out, height);
  put_i32(out, tag::blob);
  put_i32(out, size);
  const char* src = static_cast<const char*>(pixels);
  for (std::size_t y = 0; y < rows && stride != 0; ++y) {  // 0 x 2^30 has no rows to visit
    const std::size_t at = out.size();
    out.append(src + y * row, row);
    if (std::endian::native == std::endian::big && sample_bytes > 1) {
      for (std::size_t i = at; i + sample_bytes <= at + row; i += sample_bytes)
        std::reverse(out.begin() + static_cast<std::ptrdiff_t>(i),
                     out.begin() + static_cast<std::ptrdiff_t>(i + sample_bytes));
    }
    out.append(stride - row, '\0');
  }
}

void check_conversion(const ImageWire& wire, PixelCode to, const BottleLimits& limits) {
  const std::size_t count =
      static_cast<std::size_t>(wire.width) * static_cast<std::size_t>(wire.height);
  if (count == 0) return;  // empty: nothing to convert, whatever the code (as YARP)
  const std::string why = image_reading_from(wire.pixel_code, to);
  if (!why.empty()) throw ParseError(why, kId);
  if (count > limits.max_bytes / pixel_size(to))
    throw ParseError("image: " + std::to_string(wire.width) + "x" + std::to_string(wire.height) +
                         " as " + name(to) + " is over the limit of " +
                         std::to_string(limits.max_bytes) + " bytes",
                     kWidth);
}

void convert_pixels(const ImageWire& wire, PixelCode to, void* out) {
  const std::size_t width = static_cast<std::size_t>(wire.width);
  if (to == VOCAB_PIXEL_MONO_FLOAT) {
    char* o = static_cast<char*>(out);
    for (std::int32_t y = 0; y < wire.height; ++y) {
      const char* s = wire.pixels.data() + static_cast<std::size_t>(y) * wire.row_stride;
      for (std::size_t x = 0; x < width; ++x, o += sizeof(float)) {
        const float v = get_le<float>(s + x * sizeof(float));
        std::memcpy(o, &v, sizeof v);
      }
    }
    return;
  }
  const Channels& c = *channels_of(wire.pixel_code);  // check_conversion accepted it
  auto* o = static_cast<std::uint8_t*>(out);
  for (std::int32_t y = 0; y < wire.height; ++y) {
    const auto* s = reinterpret_cast<const std::uint8_t*>(wire.pixels.data()) +
                    static_cast<std::size_t>(y) * wire.row_stride;
    if (to == VOCAB_PIXEL_RGB) {
      for (std::size_t x = 0; x < width; ++x, s += c.step) {
        *o++ = s[c.r];
        *o++ = s[c.g];
        *o++ = s[c.b];
      }
    } else {  // mono: YARP's CopyPixel, (r + g + b) / 3 in integers (a grey pixel stays as it is)
      for (std::size_t x = 0; x < width; ++x, s += c.step)
        *o++ = static_cast<std::uint8_t>((s[c.r] + s[c.g] + s[c.b]) / 3);
    }
  }
}

}  // namespace detail

void write_image(const Image& image, std::string& out, Dialect d, std::int32_t quantum) {
  detail::write_image_rows(image.pixel_code, image.width, image.height, image.bytes.data(),
                           image.bytes.size(), 1, out, d, quantum);
}

void write_wire(const Image& image, std::string& out, Dialect d) { write_image(image, out, d); }

void read_wire(Image& image, std::string_view bytes, Dialect, const BottleLimits& limits) {
  const ImageWire wire = parse_image_wire(bytes, limits);
  Image got;
  got.pixel_code = pixel_size(wire.pixel_code) != 0 ? wire.pixel_code : VOCAB_PIXEL_INVALID;
  got.width = wire.width;
  got.height = wire.height;
  got.bytes.resize(wire.row_bytes * static_cast<std::size_t>(wire.height));
  for (std::int32_t y = 0; y < wire.height && wire.row_bytes != 0; ++y)
    std::memcpy(got.bytes.data() + static_cast<std::size_t>(y) * wire.row_bytes,
                wire.pixels.data() + static_cast<std::size_t>(y) * wire.row_stride, wire.row_bytes);
  image = std::move(got);
}

}  // namespace vtloc::ports
