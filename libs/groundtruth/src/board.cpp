// Board specs, camera checks, the board -> object offset and the ArUco pose estimate.
#include "vtloc/groundtruth/board.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "aruco_internal.h"
#include "vtloc/groundtruth/opencv.h"

namespace vtloc::groundtruth {
namespace {

using cv::aruco::PREDEFINED_DICTIONARY_NAME;

const std::vector<std::pair<std::string, PREDEFINED_DICTIONARY_NAME>>& dictionary_table() {
  static const std::vector<std::pair<std::string, PREDEFINED_DICTIONARY_NAME>> table = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
      {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
      {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
      {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
      {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
      {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
      {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
      {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
      {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
      {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
      {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
      {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
      {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
      {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
      {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
  };
  return table;
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

std::string join_names() {
  std::string s;
  for (const auto& n : dictionary_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

geometry::Pose pose_from_rt(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  geometry::Pose p;
  p.orientation = geometry::exp_so3(geometry::Vector3(rvec[0], rvec[1], rvec[2]));
  p.position = geometry::Vector3(tvec[0], tvec[1], tvec[2]);
  return p;
}

cv::Mat wrap(const ImageView& image) {
  if (image.data == nullptr || image.width <= 0 || image.height <= 0) {
    throw std::invalid_argument("estimate_board_pose: empty image");
  }
  if (image.channels != 1 && image.channels != 3 && image.channels != 4) {
    throw std::invalid_argument("estimate_board_pose: unsupported image with " +
                                std::to_string(image.channels) +
                                " channels (8-bit grey, BGR or BGRA expected)");
  }
  const std::size_t row = static_cast<std::size_t>(image.width) * image.channels;
  const std::size_t stride = image.stride == 0 ? row : image.stride;
  if (stride < row) {
    throw std::invalid_argument("estimate_board_pose: image stride " + std::to_string(stride) +
                                " is shorter than a row (" + std::to_string(row) + " bytes)");
  }
  // OpenCV does not write through this header: the const_cast only satisfies cv::Mat's type.
  return cv::Mat(image.height, image.width, CV_8UC(image.channels),
                 const_cast<std::uint8_t*>(image.data), stride);
}

}  // namespace

const std::vector<std::string>& dictionary_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& e : dictionary_table()) n.push_back(e.first);
    return n;
  }();
  return names;
}

int dictionary_size(const std::string& name) { return detail::dictionary(name)->bytesList.rows; }

void validate(const BoardSpec& spec) {
  const int size = dictionary_size(spec.dictionary);
  if (spec.markers_x < 1 || spec.markers_y < 1) {
    throw std::invalid_argument("board: marker counts must be >= 1, got " +
                                std::to_string(spec.markers_x) + "x" +
                                std::to_string(spec.markers_y));
  }
  if (!finite_positive(spec.marker_side)) {
    throw std::invalid_argument("board: marker side must be a finite length > 0");
  }
  if (!std::isfinite(spec.marker_gap) || spec.marker_gap < 0.0) {
    throw std::invalid_argument("board: marker gap must be a finite length >= 0");
  }
  if (spec.first_marker < 0) throw std::invalid_argument("board: first marker id must be >= 0");
  if (static_cast<long long>(spec.first_marker) + spec.marker_count() > size) {
    throw std::invalid_argument("board: " + std::to_string(spec.marker_count()) +
                                " markers from id " + std::to_string(spec.first_marker) +
                                " do not fit in " + spec.dictionary + " (" + std::to_string(size) +
                                " markers)");
  }
}

BoardSpec parse_board_spec(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("board spec '" + text + "': " + why +
                                 " (expected MXxMY:SIDE:GAP[:DICTIONARY], e.g. 6x4:0.027:0.005)");
  };
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string tok; std::getline(ss, tok, ':');) parts.push_back(tok);
  if (parts.size() < 3 || parts.size() > 4) throw bad("wrong number of fields");
  BoardSpec spec;
  const auto x = parts[0].find_first_of("xX");
  if (x == std::string::npos) throw bad("no 'x' in the marker counts");
  const auto parse_int = [&](const std::string& s) {
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      throw bad("'" + s + "' is not an integer");
    }
    if (used != s.size()) throw bad("'" + s + "' is not an integer");
    return v;
  };
  const auto parse_len = [&](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v)) throw bad("'" + s + "' is not a number");
    return v;
  };
  spec.markers_x = parse_int(parts[0].substr(0, x));
  spec.markers_y = parse_int(parts[0].substr(x + 1));
  spec.marker_side = parse_len(parts[1]);
  spec.marker_gap = parse_len(parts[2]);
  if (parts.size() == 4) spec.dictionary = parts[3];
  try {
    validate(spec);
  } catch (const std::invalid_argument& e) {
    throw bad(e.what());
  }
  return spec;
}

void validate(const CameraModel& camera) {
  if (!finite_positive(camera.fx) || !finite_positive(camera.fy)) {
    throw std::invalid_argument("camera: focal lengths fx, fy must be finite and > 0");
  }
  if (!std::isfinite(camera.cx) || !std::isfinite(camera.cy)) {
    throw std::invalid_argument("camera: principal point cx, cy must be finite");
  }
  if (camera.width <= 0 || camera.height <= 0) {
    throw std::invalid_argument("camera: image size must be > 0, got " +
                                std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  if (!camera.pose.position.allFinite() || !camera.pose.orientation.coeffs().allFinite() ||
      std::abs(camera.pose.orientation.norm() - 1.0) > 1e-6) {
    throw std::invalid_argument("camera: pose must be finite with a unit quaternion");
  }
}

namespace detail {

cv::Ptr<cv::aruco::Dictionary> dictionary(const std::string& name) {
  for (const auto& [n, id] : dictionary_table()) {
    if (n == name) return cv::aruco::getPredefinedDictionary(id);
  }
  throw std::invalid_argument("board: unknown dictionary '" + name + "' (known: " + join_names() +
                              ")");
}

cv::Ptr<cv::aruco::GridBoard> grid_board(const BoardSpec& spec) {
  return cv::aruco::GridBoard::create(
      spec.markers_x, spec.markers_y, static_cast<float>(spec.marker_side),
      static_cast<float>(spec.marker_gap), dictionary(spec.dictionary), spec.first_marker);
}

geometry::Pose board_in_opencv_frame(const BoardSpec& spec) {
  geometry::Pose p;
  p.orientation = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);  // 180 degrees about x
  p.position = geometry::Vector3(0.0, spec.height(), 0.0);
  return p;
}

}  // namespace detail

std::optional<BoardEstimate> estimate_board_pose(const ImageView& image, const BoardSpec& spec,
                                                 const CameraModel& camera,
                                                 const EstimateOptions& options) {
  const cv::Mat wrapped = wrap(image);
  validate(spec);
  validate(camera);
  if (image.width != camera.width || image.height != camera.height) {
    throw std::invalid_argument("estimate_board_pose: image is " + std::to_string(image.width) +
                                "x" + std::to_string(image.height) + " but the camera is " +
                                std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  if (options.min_markers < 1) {
    throw std::invalid_argument("estimate_board_pose: min_markers must be >= 1");
  }
  cv::Mat grey;
  if (image.channels == 1) {
    grey = wrapped;
  } else {
    cv::cvtColor(wrapped, grey, image.channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  }

  const auto board = detail::grid_board(spec);
  const cv::Ptr<cv::aruco::Board> base = board;
  auto params = cv::aruco::DetectorParameters::create();
  // Corners are refined below, after the board-guided recovery of missed markers.
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
  if (options.subpixel_window < 0) {
    throw std::invalid_argument("estimate_board_pose: subpixel_window must be >= 0");
  }
  const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  const cv::Mat dist = cv::Mat::zeros(1, 5, CV_64F);

  std::vector<std::vector<cv::Point2f>> corners, rejected;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, board->dictionary, corners, ids, params, rejected);
  if (options.refine_markers && !ids.empty()) {
    cv::aruco::refineDetectedMarkers(grey, base, corners, ids, rejected, K, dist, 10.f, 3.f, true,
                                     cv::noArray(), params);
  }
  if (options.subpixel_corners) {
    const double cells = board->dictionary->markerSize + 2.0;
    for (auto& quad : corners) {
      // The shortest side: a foreshortened marker has narrower cells along it.
      double side = std::numeric_limits<double>::infinity();
      for (int j = 0; j < 4; ++j) {
        side = std::min(side,
                        static_cast<double>(cv::norm(quad[static_cast<std::size_t>(j)] -
                                                     quad[static_cast<std::size_t>((j + 1) % 4)])));
      }
      const int win = options.subpixel_window > 0
                          ? options.subpixel_window
                          : std::clamp(static_cast<int>(0.7 * side / cells), 1, 5);
      cv::cornerSubPix(
          grey, quad, cv::Size(win, win), cv::Size(-1, -1),
          cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS, 50, 0.001));
    }
  }
  // Keep only the markers of this board (another board's markers may be in view).
  std::vector<std::vector<cv::Point2f>> used_corners;
  std::vector<int> used_ids;
  std::vector<int> board_index;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const int index = ids[i] - spec.first_marker;
    if (index < 0 || index >= spec.marker_count()) continue;
    used_corners.push_back(corners[i]);
    used_ids.push_back(ids[i]);
    board_index.push_back(index);
  }
  if (static_cast<int>(used_ids.size()) < options.min_markers) return std::nullopt;

  cv::Vec3d rvec, tvec;
  const int used =
      cv::aruco::estimatePoseBoard(used_corners, used_ids, base, K, dist, rvec, tvec, false);
  if (used < options.min_markers || used == 0) return std::nullopt;

  // RMS reprojection error over the corners of the markers used.
  std::vector<cv::Point3f> object_points;
  std::vector<cv::Point2f> image_points;
  for (std::size_t i = 0; i < used_ids.size(); ++i) {
    const auto& obj = board->objPoints[static_cast<std::size_t>(board_index[i])];
    object_points.insert(object_points.end(), obj.begin(), obj.end());
    image_points.insert(image_points.end(), used_corners[i].begin(), used_corners[i].end());
  }
  std::vector<cv::Point2f> projected;
  cv::projectPoints(object_points, rvec, tvec, K, dist, projected);
  double sum2 = 0.0;
  for (std::size_t i = 0; i < projected.size(); ++i) {
    const cv::Point2f d = projected[i] - image_points[i];
    sum2 += static_cast<double>(d.x) * d.x + static_cast<double>(d.y) * d.y;
  }

  BoardEstimate e;
  const geometry::Pose opencv_board_in_camera = pose_from_rt(rvec, tvec);
  e.board_in_camera = opencv_board_in_camera * detail::board_in_opencv_frame(spec);
  e.board_in_root = camera.pose * e.board_in_camera;
  e.markers = used;
  e.marker_ids = used_ids;
  std::sort(e.marker_ids.begin(), e.marker_ids.end());
  e.reprojection_error_px = std::sqrt(sum2 / static_cast<double>(projected.size()));
  return e;
}

ImageView view_of(const cv::Mat& image) {
  if (image.empty()) throw std::invalid_argument("estimate_board_pose: empty image");
  if (image.dims != 2 || image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)) {
    throw std::invalid_argument("estimate_board_pose: unsupported cv::Mat type " +
                                cv::typeToString(image.type()) +
                                " (CV_8UC1, CV_8UC3 or CV_8UC4 expected)");
  }
  return {image.cols, image.rows, image.channels(), image.step[0], image.data};
}

std::optional<BoardEstimate> estimate_board_pose(const cv::Mat& image, const BoardSpec& spec,
                                                 const CameraModel& camera,
                                                 const EstimateOptions& options) {
  return estimate_board_pose(view_of(image), spec, camera, options);
}

geometry::Pose board_to_object(const geometry::Vector3& box_size) {
  if (!box_size.allFinite() || (box_size.array() <= 0.0).any()) {
    throw std::invalid_argument("object size: w, d, h must be finite and > 0");
  }
  geometry::Pose p;
  p.position = geometry::Vector3(box_size.x() / 2, box_size.y() / 2, -box_size.z() / 2);
  return p;
}

geometry::Pose sheet_to_object(const BoardSpec& spec, const geometry::Vector3& box_size) {
  validate(spec);
  geometry::Pose p = board_to_object(box_size);
  const double margin = 0.5 * spec.marker_side;
  if (spec.width() + 2 * margin > box_size.x() || spec.height() + 2 * margin > box_size.y()) {
    throw std::invalid_argument("board sheet: the printed board is larger than the box's top face");
  }
  p.position -= geometry::Vector3(margin, margin, 0.0);
  return p;
}

geometry::Pose object_pose(const geometry::Pose& board_in_root, const geometry::Vector3& size) {
  return board_in_root * board_to_object(size);
}

geometry::Pose board_pose(const geometry::Pose& object_in_root, const geometry::Vector3& size) {
  return object_in_root * board_to_object(size).inverse();
}

}  // namespace vtloc::groundtruth
