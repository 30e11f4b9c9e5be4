#pragma once
// Synthetic camera images of an ArUco grid board, for tests and demos: every pixel is the exact
// perspective image (ray / board-plane intersection, i.e. the plane's homography) of the board,
// point-sampled `supersample`² times per pixel and box-averaged, on a uniform grey background,
// with optional Gaussian pixel noise from a seeded generator.
#include <cstdint>
#include <string>

#include "vtloc/groundtruth/board.h"

namespace vtloc::groundtruth {

struct RenderOptions {
  int background = 128;      ///< grey level outside the board, 0..255
  double margin = -1.0;      ///< white border around the markers, m (< 0: half a marker side)
  int supersample = 4;       ///< samples per pixel along each axis, 1..16
  double noise_sigma = 0.0;  ///< Gaussian pixel noise, grey levels (>= 0)
  std::uint64_t seed = 1;    ///< seed of the noise generator
};

/// Image of `spec` at `board_in_root` (board frame as in board.h) seen by `camera` (its width
/// and height give the image size). Pixels whose ray misses the board, or meets its plane behind
/// the camera, show the background. Throws std::invalid_argument for bad inputs.
GrayImage render_board(const BoardSpec& spec, const CameraModel& camera,
                       const geometry::Pose& board_in_root, const RenderOptions& options = {});

/// The board to print (OpenCV's GridBoard::draw): `pixels_per_metre` sets the scale (e.g. 300 dpi
/// is 300 / 0.0254), with a white margin of half a marker side around the markers. Marker
/// positions are rounded to whole pixels by OpenCV. Throws for a bad spec or a scale giving
/// markers under 8 pixels or images over 20000 pixels.
GrayImage board_printout(const BoardSpec& spec, double pixels_per_metre);

/// Fills the axis-aligned rectangle [x0, x1) x [y0, y1) (clipped to the image) with `value`.
void fill_rectangle(GrayImage& image, int x0, int y0, int x1, int y1, std::uint8_t value);

/// Reads an image file (PNG, JPEG, ... as OpenCV's imread) as 8-bit grey; throws
/// std::runtime_error naming the file when it cannot be read.
GrayImage read_gray_image(const std::string& path);
/// Writes a PNG (or any format OpenCV's imwrite knows by the extension); throws on failure.
void write_image(const std::string& path, const GrayImage& image);

}  // namespace vtloc::groundtruth
