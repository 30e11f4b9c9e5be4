#pragma once
// The image files of a dataset folder, as yarpdatadumper's image and depth modes write them
// (YARP 3.12.3, DumpImage::toFile and sig/ImageFile.cpp) and yarpdataplayer reads them back:
//
//   colour (rgb)   00000012.ppm    "P6\n<w> <h>\n255\n" then the rows, 3 bytes a pixel
//   grey (mono)    00000012.pgm    "P5\n<w> <h>\n255\n" then the rows, 1 byte a pixel
//   depth (dec)    00000012.float  size_t h, size_t w (8 bytes each, little-endian here), then
//                                  h * w 32-bit floats (metres), row by row
//
// The number is the dumper's count of the messages it wrote on that port (from 0), and the line
// of data.log names the file and the pixel code: "00000012.ppm [rgb]". info.log says "Type:
// Image;" for ppm/pgm folders and "Type: Depth;" for float ones.
#include <cstdint>
#include <filesystem>
#include <string>

#include "vtloc/ports/image.h"

namespace vtloc::dataset {

inline constexpr const char* kImageType = "Image";
inline constexpr const char* kDepthType = "Depth";

/// "00000012.ppm" for the image numbered 12 with extension ".ppm".
std::string image_file_name(std::uint64_t number, const std::string& extension);

/// The file's extension and the data.log pixel code for an image of this code: ".ppm" for rgb,
/// ".pgm" for mono, ".float" for dec (32-bit float). Throws std::invalid_argument for others.
std::string image_extension(std::int32_t pixel_code);

/// Writes `image` (rgb, mono or dec) as `path`; throws std::runtime_error naming the file when
/// it cannot be written, std::invalid_argument for another pixel code.
void write_image_file(const std::filesystem::path& path, const ports::Image& image);

/// Reads a .ppm, .pgm (maxval 255) or .float file into an image (rgb, mono, dec). The sizes it
/// declares are checked against the file's size before anything is allocated; every problem is
/// a DatasetError naming the file.
ports::Image read_image_file(const std::filesystem::path& path);

}  // namespace vtloc::dataset
