#pragma once
// The ground-truth tracker's one assembly, used by vtloc-gtruth-tracker and vtloc-experiment:
// per camera image, the board's pose (estimate_board_pose), the object's pose through the board
// offset, and the optional constant-velocity smoothing (smoother.h) in the images' time.
#include <optional>
#include <string>

#include "vtloc/groundtruth/board.h"
#include "vtloc/groundtruth/smoother.h"

namespace vtloc::groundtruth {

struct BoardTrackerConfig {
  BoardSpec board;
  CameraModel camera;
  /// The object frame in the board frame (sheet_to_object for the sheet on a box).
  geometry::Pose object_in_board;
  EstimateOptions estimate;
  std::optional<SmootherConfig> smoothing;  // none: every pose as measured
};

struct TrackedPose {
  BoardEstimate board;            // the board's pose and the markers used
  geometry::Pose object_in_root;  // after the offset (and the smoothing, when on)
};

class BoardTracker {
 public:
  /// Throws std::invalid_argument for a bad board, camera or smoothing configuration.
  explicit BoardTracker(BoardTrackerConfig config);

  /// The object's pose in the image taken at `time` (s), or nullopt with why() set when the
  /// board is not seen. A time that does not advance restarts the smoothing. Throws
  /// std::invalid_argument for an image of another size than the camera's.
  std::optional<TrackedPose> track(const ImageView& image, double time);
  /// Why the last image gave no pose ("" after one that did).
  const std::string& why() const { return why_; }

  void set_offset(const geometry::Pose& object_in_board);
  /// Forgets the smoothing's state (e.g. after stop / start).
  void reset();
  const BoardTrackerConfig& config() const { return config_; }

 private:
  BoardTrackerConfig config_;
  std::optional<PoseSmoother> smoother_;
  double last_time_ = 0.0;
  std::string why_;
};

}  // namespace vtloc::groundtruth
