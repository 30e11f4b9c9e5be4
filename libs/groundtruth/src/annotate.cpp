// Drawings on the camera image: the markers of a board estimate and frames' axes.
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "vtloc/groundtruth/opencv.h"

namespace vtloc::groundtruth {

namespace {

std::optional<cv::Point> project(const CameraModel& camera, const geometry::Vector3& root_point) {
  const geometry::Vector3 p = camera.pose.inverse_transform(root_point);
  if (p.z() <= 1e-6) return std::nullopt;
  return cv::Point(static_cast<int>(std::lround(camera.fx * p.x() / p.z() + camera.cx)),
                   static_cast<int>(std::lround(camera.fy * p.y() / p.z() + camera.cy)));
}

void line(cv::Mat& image, const std::optional<cv::Point>& a, const std::optional<cv::Point>& b,
          const cv::Scalar& colour) {
  if (a && b) cv::line(image, *a, *b, colour, 2, cv::LINE_AA);
}

}  // namespace

void draw_estimate(cv::Mat& bgr, const BoardEstimate& estimate, const BoardSpec& spec,
                   const CameraModel& camera, const std::vector<geometry::Pose>& frames_in_root,
                   double axis_length) {
  if (bgr.type() != CV_8UC3 || bgr.cols != camera.width || bgr.rows != camera.height) {
    throw std::invalid_argument("draw_estimate: needs an 8-bit BGR image of the camera's size");
  }
  const double pitch = spec.marker_side + spec.marker_gap, s = spec.marker_side;
  for (const int id : estimate.marker_ids) {
    const int i = id - spec.first_marker;
    // Marker rows count from the top of the printed board, whose frame has y up (board.h).
    const double x0 = (i % spec.markers_x) * pitch;
    const double y1 = spec.height() - (i / spec.markers_x) * pitch;
    const geometry::Vector3 corners[4] = {
        {x0, y1, 0}, {x0 + s, y1, 0}, {x0 + s, y1 - s, 0}, {x0, y1 - s, 0}};
    std::optional<cv::Point> image_corners[4];
    for (int k = 0; k < 4; ++k)
      image_corners[k] = project(camera, estimate.board_in_root.transform(corners[k]));
    for (int k = 0; k < 4; ++k)
      line(bgr, image_corners[k], image_corners[(k + 1) % 4], {0, 255, 0});
    if (image_corners[0]) {
      cv::putText(bgr, std::to_string(id), *image_corners[0] + cv::Point(3, 14),
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 200, 255}, 1, cv::LINE_AA);
    }
  }
  const cv::Scalar colours[3] = {{0, 0, 255}, {0, 255, 0}, {255, 0, 0}};  // BGR: x, y, z
  for (const auto& frame : frames_in_root) {
    const auto origin = project(camera, frame.position);
    for (int axis = 0; axis < 3; ++axis) {
      geometry::Vector3 tip = geometry::Vector3::Zero();
      tip[axis] = axis_length;
      line(bgr, origin, project(camera, frame.transform(tip)), colours[axis]);
    }
  }
}

}  // namespace vtloc::groundtruth
