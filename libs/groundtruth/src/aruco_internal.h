#pragma once
// OpenCV-side helpers shared by the estimator and the renderer.
#include <opencv2/aruco.hpp>

#include "vtloc/groundtruth/board.h"

namespace vtloc::groundtruth::detail {

/// Predefined dictionary by name (throws std::invalid_argument if unknown).
cv::Ptr<cv::aruco::Dictionary> dictionary(const std::string& name);
/// OpenCV grid board of a validated spec.
cv::Ptr<cv::aruco::GridBoard> grid_board(const BoardSpec& spec);
/// Pose of the board frame (board.h) in OpenCV's GridBoard frame (origin top-left corner, y down,
/// z into the board): p_cv = (x, height - y, -z). The map is its own inverse.
geometry::Pose board_in_opencv_frame(const BoardSpec& spec);

}  // namespace vtloc::groundtruth::detail
