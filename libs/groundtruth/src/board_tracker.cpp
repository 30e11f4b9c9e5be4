#include "vtloc/groundtruth/board_tracker.h"

#include <stdexcept>

namespace vtloc::groundtruth {

BoardTracker::BoardTracker(BoardTrackerConfig config) : config_(std::move(config)) {
  validate(config_.board);
  validate(config_.camera);
  if (config_.smoothing) smoother_.emplace(*config_.smoothing);  // validates it
}

std::optional<TrackedPose> BoardTracker::track(const ImageView& image, double time) {
  const CameraModel& cam = config_.camera;
  if (image.width != cam.width || image.height != cam.height) {
    throw std::invalid_argument("image " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " but the camera is " +
                                std::to_string(cam.width) + "x" + std::to_string(cam.height));
  }
  const auto estimate = estimate_board_pose(image, config_.board, cam, config_.estimate);
  if (!estimate) {
    why_ = "board not seen: fewer than " + std::to_string(config_.estimate.min_markers) +
           " of its markers found";
    return std::nullopt;
  }
  why_.clear();
  TrackedPose out{*estimate, estimate->board_in_root * config_.object_in_board};
  if (smoother_) {
    if (smoother_->initialised() && !(time > last_time_)) smoother_->reset();
    out.object_in_root = smoother_->update(time, out.object_in_root);
  }
  last_time_ = time;
  return out;
}

void BoardTracker::set_offset(const geometry::Pose& object_in_board) {
  config_.object_in_board = object_in_board;
  reset();
}

void BoardTracker::reset() {
  if (smoother_) smoother_->reset();
}

}  // namespace vtloc::groundtruth
