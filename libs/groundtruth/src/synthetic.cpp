// Synthetic board images: exact ray / board-plane intersection per sample, supersampled.
#include "vtloc/groundtruth/synthetic.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/aruco.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <stdexcept>

#include "aruco_internal.h"
#include "vtloc/groundtruth/board_texture.h"

namespace vtloc::groundtruth {

GrayImage render_board(const BoardSpec& spec, const CameraModel& camera,
                       const geometry::Pose& board_in_root, const RenderOptions& options) {
  validate(spec);
  validate(camera);
  if (!board_in_root.position.allFinite() || !board_in_root.orientation.coeffs().allFinite() ||
      std::abs(board_in_root.orientation.norm() - 1.0) > 1e-6) {
    throw std::invalid_argument("render_board: board pose must be finite with a unit quaternion");
  }
  if (options.background < 0 || options.background > 255) {
    throw std::invalid_argument("render_board: background must be in 0..255");
  }
  if (options.supersample < 1 || options.supersample > 16) {
    throw std::invalid_argument("render_board: supersample must be in 1..16");
  }
  if (!std::isfinite(options.noise_sigma) || options.noise_sigma < 0.0) {
    throw std::invalid_argument("render_board: noise sigma must be finite and >= 0");
  }
  if (!std::isfinite(options.margin)) {
    throw std::invalid_argument("render_board: margin must be finite");
  }

  const BoardTexture texture(spec, options.margin);

  // Board plane in the camera frame, in OpenCV's board frame (origin top-left, x right, y down):
  // a point (X, Y) of the printed board is at t + X r1 + Y r2.
  const geometry::Pose cv_board_in_camera =
      camera.pose.inverse() * board_in_root * detail::board_in_opencv_frame(spec).inverse();
  const geometry::Matrix3 R = cv_board_in_camera.rotation();
  const geometry::Vector3 r1 = R.col(0), r2 = R.col(1), n = R.col(2);
  const geometry::Vector3 t = cv_board_in_camera.position;
  const double n_dot_t = n.dot(t);
  const double board_h = spec.height();
  const auto colour_at = [&](double X, double Y) -> double {
    return texture.grey(X, board_h - Y).value_or(options.background);
  };

  const int k = options.supersample;
  GrayImage image;
  image.width = camera.width;
  image.height = camera.height;
  image.pixels.resize(static_cast<std::size_t>(camera.width) * camera.height);
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      double sum = 0.0;
      for (int sy = 0; sy < k; ++sy) {
        for (int sx = 0; sx < k; ++sx) {
          // Sample positions spread evenly over the pixel [x - 1/2, x + 1/2] x [y - 1/2, y + 1/2].
          const double u = x - 0.5 + (sx + 0.5) / k;
          const double v = y - 0.5 + (sy + 0.5) / k;
          const geometry::Vector3 ray((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy,
                                      1.0);
          const double n_dot_ray = n.dot(ray);
          double value = options.background;
          if (std::abs(n_dot_ray) > 1e-12) {
            const double lambda = n_dot_t / n_dot_ray;  // ray parameter of the plane hit
            if (lambda > 0.0) {
              const geometry::Vector3 d = lambda * ray - t;
              value = colour_at(r1.dot(d), r2.dot(d));
            }
          }
          sum += value;
        }
      }
      double value = sum / (k * k);
      if (options.noise_sigma > 0.0) value += options.noise_sigma * noise(rng);
      image.pixels[static_cast<std::size_t>(y) * camera.width + x] =
          static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
  return image;
}

namespace {

// Copies an 8-bit single-channel matrix (rows may be padded) into a GrayImage.
GrayImage to_gray_image(const cv::Mat& m) {
  GrayImage image;
  image.width = m.cols;
  image.height = m.rows;
  image.pixels.resize(static_cast<std::size_t>(m.cols) * m.rows);
  for (int y = 0; y < m.rows; ++y) {
    std::copy_n(m.ptr<std::uint8_t>(y), m.cols,
                image.pixels.begin() + static_cast<std::ptrdiff_t>(y) * m.cols);
  }
  return image;
}

}  // namespace

GrayImage board_printout(const BoardSpec& spec, double pixels_per_metre) {
  validate(spec);
  if (!std::isfinite(pixels_per_metre) || spec.marker_side * pixels_per_metre < 8.0) {
    throw std::invalid_argument("board_printout: markers would be under 8 pixels");
  }
  const int margin = static_cast<int>(std::lround(0.5 * spec.marker_side * pixels_per_metre));
  const double w = std::round(spec.width() * pixels_per_metre) + 2.0 * margin;
  const double h = std::round(spec.height() * pixels_per_metre) + 2.0 * margin;
  if (w > 20000 || h > 20000) {
    throw std::invalid_argument("board_printout: image would be over 20000 pixels");
  }
  cv::Mat m;
  detail::grid_board(spec)->draw(cv::Size(static_cast<int>(w), static_cast<int>(h)), m, margin, 1);
  return to_gray_image(m);
}

void fill_rectangle(GrayImage& image, int x0, int y0, int x1, int y1, std::uint8_t value) {
  x0 = std::clamp(x0, 0, image.width);
  x1 = std::clamp(x1, 0, image.width);
  y0 = std::clamp(y0, 0, image.height);
  y1 = std::clamp(y1, 0, image.height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x)
      image.pixels[static_cast<std::size_t>(y) * image.width + x] = value;
  }
}

GrayImage read_gray_image(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error("cannot read image '" + path + "' (no such file)");
  }
  // OpenCV logs its own warning for unreadable files: the exception below says it in one line.
  const auto level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  cv::Mat m;
  try {
    m = cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    cv::utils::logging::setLogLevel(level);
    throw std::runtime_error("cannot read image '" + path + "': " + e.what());
  }
  cv::utils::logging::setLogLevel(level);
  if (m.empty()) {
    throw std::runtime_error("cannot read image '" + path + "' (not an image OpenCV can decode)");
  }
  return to_gray_image(m);
}

void write_image(const std::string& path, const GrayImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height) {
    throw std::invalid_argument("write_image: empty or inconsistent image");
  }
  const cv::Mat m(image.height, image.width, CV_8UC1,
                  const_cast<std::uint8_t*>(image.pixels.data()));
  bool ok = false;
  try {
    ok = cv::imwrite(path, m);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write image '" + path + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write image '" + path + "'");
}

}  // namespace vtloc::groundtruth
