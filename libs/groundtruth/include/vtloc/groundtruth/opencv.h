#pragma once
// cv::Mat front end of the ground-truth estimator (the only public header that needs OpenCV).
#include <opencv2/core.hpp>

#include "vtloc/groundtruth/board.h"

namespace vtloc::groundtruth {

/// A view of an 8-bit 1-, 3- or 4-channel cv::Mat; throws std::invalid_argument for an empty
/// matrix or another type (depth other than CV_8U, 2 channels, more than 2 dimensions).
ImageView view_of(const cv::Mat& image);
/// estimate_board_pose on a cv::Mat.
std::optional<BoardEstimate> estimate_board_pose(const cv::Mat& image, const BoardSpec& spec,
                                                 const CameraModel& camera,
                                                 const EstimateOptions& options = {});

/// Draws on an 8-bit BGR image (the camera's): the outline of every board marker the estimate
/// used, where its pose puts it (green), with its id, and the axes of each frame in
/// `frames_in_root` (x red, y green, z blue, `axis_length` m long). Points behind the camera
/// are not drawn. Throws std::invalid_argument for another image type or size.
void draw_estimate(cv::Mat& bgr, const BoardEstimate& estimate, const BoardSpec& spec,
                   const CameraModel& camera, const std::vector<geometry::Pose>& frames_in_root,
                   double axis_length = 0.05);

}  // namespace vtloc::groundtruth
