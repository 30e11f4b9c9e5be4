#pragma once
// Ground truth from an ArUco grid board glued on the object, seen by a calibrated camera.
//
// Frames (all poses map child-frame points to the parent frame, as geometry::Pose does):
//  * Camera frame: OpenCV's pinhole axes, x right, y down, z forward (optical axis); no lens
//    distortion. CameraModel::pose is the camera frame in the root frame.
//  * Board frame (the thesis' convention): origin at the outer corner of the bottom-left marker
//    of the board as printed (marker ids increase left to right, then top to bottom, from the
//    top-left marker), x to the right along a row, y up along a column, z out of the board
//    (towards a camera that sees it). The board spans [0, width] x [0, height] x {0}.
//    (OpenCV 4.6's GridBoard uses the top-left corner with y down and z into the board; the
//    conversion is internal.)
//  * Object frame of a box w x d x h with the board in one corner of its top face:
//    board -> box centre offset (w/2, d/2, -h/2), no rotation.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::groundtruth {

/// Layout of an ArUco grid board (lengths in metres).
struct BoardSpec {
  std::string dictionary = "DICT_4X4_250";  ///< one of dictionary_names()
  int markers_x = 6;                        ///< markers per row
  int markers_y = 4;                        ///< markers per column
  double marker_side = 0.027;
  double marker_gap = 0.005;
  int first_marker = 0;  ///< id of the top-left marker; ids run row by row

  double width() const { return markers_x * marker_side + (markers_x - 1) * marker_gap; }
  double height() const { return markers_y * marker_side + (markers_y - 1) * marker_gap; }
  int marker_count() const { return markers_x * markers_y; }
};

/// The predefined OpenCV dictionaries accepted in BoardSpec::dictionary.
const std::vector<std::string>& dictionary_names();
/// Number of markers in a predefined dictionary (throws std::invalid_argument if unknown).
int dictionary_size(const std::string& name);
/// Throws std::invalid_argument naming the first bad field (unknown dictionary, non-positive
/// counts or lengths, ids beyond the dictionary, ...).
void validate(const BoardSpec& spec);
/// "MXxMY:SIDE:GAP[:DICTIONARY]", e.g. "6x4:0.027:0.005" or "5x7:0.04:0.01:DICT_5X5_100";
/// the result is validated.
BoardSpec parse_board_spec(const std::string& text);

/// Pinhole camera without distortion, and its pose in the root frame.
struct CameraModel {
  double fx = 0, fy = 0, cx = 0, cy = 0;  ///< pixels; pixel centres at integer coordinates
  int width = 0, height = 0;              ///< image size in pixels
  geometry::Pose pose;                    ///< camera frame -> root frame
};
/// Throws std::invalid_argument for non-finite or non-positive focal lengths, non-positive
/// image sizes or a non-unit orientation.
void validate(const CameraModel& camera);
/// The model of a camera described elsewhere by a pinhole struct with members fx, fy, cx, cy,
/// width, height (sim::CameraIntrinsics: the simulated camera that renders the board).
template <class Pinhole>
CameraModel camera_model(const Pinhole& k, const geometry::Pose& pose) {
  CameraModel m;
  m.fx = k.fx, m.fy = k.fy, m.cx = k.cx, m.cy = k.cy;
  m.width = k.width, m.height = k.height;
  m.pose = pose;
  return m;
}

/// A borrowed 8-bit image: 1 (grey), 3 (BGR) or 4 (BGRA) interleaved channels, rows `stride`
/// bytes apart (stride 0 means width * channels).
struct ImageView {
  int width = 0, height = 0, channels = 1;
  std::size_t stride = 0;
  const std::uint8_t* data = nullptr;
};

/// An owned 8-bit grey image, row-major without padding.
struct GrayImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;

  ImageView view() const {
    return {width, height, 1, static_cast<std::size_t>(width), pixels.data()};
  }
  std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

struct EstimateOptions {
  int min_markers = 1;           ///< fewer markers detected on the board -> no estimate
  bool refine_markers = true;    ///< recover missed markers from the board layout
  bool subpixel_corners = true;  ///< sub-pixel corner refinement (much more accurate)
  /// Half-size of the sub-pixel corner search window, pixels; 0: per marker, 0.7 of a bit cell
  /// along its shortest side in the image, clamped to 1..5 (a window wider than a cell drifts
  /// towards the corners of the marker's inner bits: 3 px reprojection error for 27 mm markers
  /// at 0.6 m with 5; the shortest side keeps steeply tilted markers at ~0.3 px).
  int subpixel_window = 0;
};

struct BoardEstimate {
  geometry::Pose board_in_camera;      ///< board frame -> camera frame
  geometry::Pose board_in_root;        ///< board frame -> root frame
  int markers = 0;                     ///< board markers used for the pose
  std::vector<int> marker_ids;         ///< their ids, ascending
  double reprojection_error_px = 0.0;  ///< RMS distance of their corners to the reprojection
};

/// Detects the board's markers in `image` and estimates the board pose (OpenCV ArUco
/// detectMarkers + estimatePoseBoard). nullopt when fewer than options.min_markers of the
/// board's markers are found. Throws std::invalid_argument for an empty image, an unsupported
/// channel count, an image whose size differs from the camera's (when camera.width/height are
/// set), or a bad spec/camera.
std::optional<BoardEstimate> estimate_board_pose(const ImageView& image, const BoardSpec& spec,
                                                 const CameraModel& camera,
                                                 const EstimateOptions& options = {});

/// Board frame -> object frame offset for a box of size (w, d, h) with the board on its top
/// face, board origin at a corner of that face: the object (box centre) in the board frame,
/// translation (w/2, d/2, -h/2), identity rotation. Throws for non-positive or non-finite sizes.
geometry::Pose board_to_object(const geometry::Vector3& box_size);
/// The same for the printed sheet of board_printout (the markers in a white margin of half a
/// marker side) glued in the corner of the top face: the board origin half a marker side in
/// from the face's corner along x and y, so every marker has its white quiet zone (a marker on
/// the face's edge is seen against the box's side and is often not detected).
geometry::Pose sheet_to_object(const BoardSpec& spec, const geometry::Vector3& box_size);
/// Object pose in the root frame from the board pose: board_in_root * board_to_object(size).
geometry::Pose object_pose(const geometry::Pose& board_in_root, const geometry::Vector3& box_size);
/// The board pose that gives `object_in_root` (inverse of object_pose).
geometry::Pose board_pose(const geometry::Pose& object_in_root, const geometry::Vector3& box_size);

}  // namespace vtloc::groundtruth
