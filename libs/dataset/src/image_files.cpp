#include "vtloc/dataset/image_files.h"

#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "vtloc/dataset/dataset_error.h"

namespace vtloc::dataset {

namespace {

// Reads the netpbm header "P6 <w> <h> <maxval>" and one whitespace byte; returns the offset
// of the pixels.
std::size_t netpbm_header(const std::string& bytes, const std::filesystem::path& path, char& kind,
                          long& width, long& height) {
  std::size_t at = 0;
  const auto fail = [&](const std::string& why) -> void { throw DatasetError(path, 0, why); };
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '6'))
    fail("not a binary PPM (P6) or PGM (P5) file");
  kind = bytes[1];
  at = 2;
  long fields[3] = {0, 0, 0};
  for (long& field : fields) {
    while (at < bytes.size() &&
           (std::isspace(static_cast<unsigned char>(bytes[at])) || bytes[at] == '#')) {
      if (bytes[at] == '#') {  // a comment runs to the end of its line
        while (at < bytes.size() && bytes[at] != '\n') ++at;
      } else {
        ++at;
      }
    }
    std::size_t digits = 0;
    while (at < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[at])) && digits < 9) {
      field = 10 * field + (bytes[at++] - '0');
      ++digits;
    }
    if (digits == 0) fail("truncated or malformed header (width, height, maxval)");
  }
  if (at >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[at])))
    fail("malformed header: no whitespace after maxval");
  ++at;
  if (fields[2] != 255) fail("maxval " + std::to_string(fields[2]) + " (only 255 is read)");
  width = fields[0];
  height = fields[1];
  return at;
}

}  // namespace

std::string image_file_name(std::uint64_t number, const std::string& extension) {
  char name[32];
  std::snprintf(name, sizeof name, "%08llu", static_cast<unsigned long long>(number));
  return name + extension;
}

std::string image_extension(std::int32_t code) {
  switch (code) {
    case ports::VOCAB_PIXEL_RGB:
      return ".ppm";
    case ports::VOCAB_PIXEL_MONO:
      return ".pgm";
    case ports::VOCAB_PIXEL_MONO_FLOAT:
      return ".float";
    default:
      throw std::invalid_argument("image files: pixel code " + ports::pixel_code_name(code) +
                                  " is not recorded (rgb, mono, dec)");
  }
}

void write_image_file(const std::filesystem::path& path, const ports::Image& image) {
  const std::string extension = image_extension(image.pixel_code);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path.string() + ": cannot be written");
  if (extension == ".float") {
    // The dumper's SaveFloatRaw: two size_t (height, width), then the floats.
    const std::uint64_t dims[2] = {static_cast<std::uint64_t>(image.height),
                                   static_cast<std::uint64_t>(image.width)};
    out.write(reinterpret_cast<const char*>(dims), sizeof dims);
  } else {
    out << (extension == ".ppm" ? "P6" : "P5") << '\n'
        << image.width << ' ' << image.height << '\n'
        << 255 << '\n';
  }
  out.write(reinterpret_cast<const char*>(image.bytes.data()),
            static_cast<std::streamsize>(image.bytes.size()));
  out.flush();
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

ports::Image read_image_file(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw DatasetError(path, 0, "cannot be read (" + ec.message() + ")");
  if (size > (std::uint64_t{1} << 28)) throw DatasetError(path, 0, "larger than 256 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DatasetError(path, 0, "cannot be opened");
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  ports::Image image;
  std::size_t at = 0;
  std::size_t pixel = 0;
  if (path.extension() == ".float") {
    std::uint64_t dims[2] = {0, 0};
    if (bytes.size() < sizeof dims) throw DatasetError(path, 0, "truncated header");
    std::memcpy(dims, bytes.data(), sizeof dims);
    if (dims[0] > 65535 || dims[1] > 65535)
      throw DatasetError(path, 0,
                         "declared size " + std::to_string(dims[1]) + "x" +
                             std::to_string(dims[0]) + " is not an image's");
    image.pixel_code = ports::VOCAB_PIXEL_MONO_FLOAT;
    image.height = static_cast<std::int32_t>(dims[0]);
    image.width = static_cast<std::int32_t>(dims[1]);
    at = sizeof dims;
    pixel = 4;
  } else if (path.extension() == ".ppm" || path.extension() == ".pgm") {
    char kind = 0;
    long w = 0, h = 0;
    at = netpbm_header(bytes, path, kind, w, h);
    if (w > 65535 || h > 65535) throw DatasetError(path, 0, "declared size is not an image's");
    image.pixel_code = kind == '6' ? ports::VOCAB_PIXEL_RGB : ports::VOCAB_PIXEL_MONO;
    image.width = static_cast<std::int32_t>(w);
    image.height = static_cast<std::int32_t>(h);
    pixel = kind == '6' ? 3 : 1;
  } else {
    throw DatasetError(path, 0, "not an image file this player reads (.ppm, .pgm, .float)");
  }
  const std::uint64_t expected =
      static_cast<std::uint64_t>(image.width) * static_cast<std::uint64_t>(image.height) * pixel;
  if (bytes.size() - at != expected)
    throw DatasetError(path, 0,
                       "holds " + std::to_string(bytes.size() - at) + " bytes of pixels, " +
                           std::to_string(image.width) + "x" + std::to_string(image.height) +
                           " needs " + std::to_string(expected));
  image.bytes.assign(bytes.begin() + static_cast<std::ptrdiff_t>(at), bytes.end());
  return image;
}

}  // namespace vtloc::dataset
